#include "common/number_text.h"

#include <charconv>
#include <cmath>
#include <sstream>

#include "common/options.h"

namespace cgw {
namespace {

// from_chars accepts "nan", "inf" and a leading '-' on its own terms; the caller checks the rest.
template <typename T>
bool read_all(std::string_view text, T& value) {
  if (text.empty()) return false;
  const char* end = text.data() + text.size();
  const auto [stop, ec] = std::from_chars(text.data(), end, value);
  return ec == std::errc{} && stop == end;
}

[[noreturn]] void refuse(std::string_view text, const std::string& what, const std::string& kind,
                         double lo, double hi) {
  throw UsageError(what + " " + (text.empty() ? std::string("''") : std::string(text)) +
                   ": expected " + kind + " in [" + number_text(lo) + ", " + number_text(hi) + "]");
}

}  // namespace

std::string number_text(double value) {
  if (std::isfinite(value) && value == std::trunc(value) && std::fabs(value) < 1e15) {
    return std::to_string(static_cast<std::int64_t>(value));
  }
  std::ostringstream out;
  out << value;
  return out.str();
}

std::int64_t parse_whole_number(std::string_view text, const std::string& what, std::int64_t lo,
                                std::int64_t hi) {
  std::int64_t value = 0;
  if (!read_all(text, value) || value < lo || value > hi) {
    refuse(text, what, "a whole number", static_cast<double>(lo), static_cast<double>(hi));
  }
  return value;
}

double parse_real_number(std::string_view text, const std::string& what, double lo, double hi) {
  double value = 0.0;
  // from_chars's general format takes no "0x" prefix; the letters of nan and inf are refused here.
  const bool plain = text.find_first_not_of("0123456789.eE+-") == std::string_view::npos;
  if (!plain || !read_all(text, value) || !std::isfinite(value) || value < lo || value > hi) {
    refuse(text, what, "a number", lo, hi);
  }
  return value;
}

std::int64_t parse_count(std::string_view text, const std::string& what, std::int64_t lo,
                         std::int64_t hi) {
  const double lo_d = static_cast<double>(lo), hi_d = static_cast<double>(hi);
  double value = 0.0;
  const bool plain = text.find_first_not_of("0123456789.eE+") == std::string_view::npos;
  if (!plain || !read_all(text, value) || value != std::trunc(value) || value < lo_d ||
      value > hi_d) {
    refuse(text, what, "a whole number", lo_d, hi_d);
  }
  return static_cast<std::int64_t>(value);
}

}  // namespace cgw
