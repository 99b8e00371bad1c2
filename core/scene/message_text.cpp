#include "scene/message_text.h"

#include <cstdio>
#include <nlohmann/json.hpp>

namespace cgw::scene_io {

namespace {
constexpr std::string_view kEllipsis = "...";
constexpr unsigned char kUtf8ContinuationMask = 0xC0;
constexpr unsigned char kUtf8ContinuationBits = 0x80;
constexpr std::size_t kNumberBufferSize = 32;
}  // namespace

bool is_utf8_continuation(char c) {
  return (static_cast<unsigned char>(c) & kUtf8ContinuationMask) == kUtf8ContinuationBits;
}

std::string shorten(std::string_view text, std::size_t max_bytes) {
  if (text.size() <= max_bytes) return std::string(text);
  std::size_t end = max_bytes;
  while (end > 0 && is_utf8_continuation(text[end])) --end;  // never split a character
  return std::string(text.substr(0, end)) + std::string(kEllipsis);
}

std::string quoted_text(std::string_view text, std::size_t max_bytes) {
  // nlohmann escapes control characters; `replace` keeps invalid UTF-8 from throwing.
  return nlohmann::json(shorten(text, max_bytes))
      .dump(-1, ' ', false, nlohmann::json::error_handler_t::replace);
}

std::string format_number(double value) {
  char buffer[kNumberBufferSize];
  std::snprintf(buffer, sizeof buffer, "%g", value);
  return buffer;
}

}  // namespace cgw::scene_io
