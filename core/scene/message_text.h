// Small helpers that keep error messages readable whatever the input holds: long strings are
// shortened, keys are quoted and escaped, numbers are printed compactly.
#pragma once

#include <cstddef>
#include <string>
#include <string_view>

namespace cgw::scene_io {

inline constexpr std::size_t kMaxShownChars = 60;  // of a key or token quoted in a message

// True for the second and later bytes of a UTF-8 encoded character.
bool is_utf8_continuation(char c);

// `text` cut to at most `max_bytes` bytes on a UTF-8 character boundary, with "..." when cut.
std::string shorten(std::string_view text, std::size_t max_bytes = kMaxShownChars);

// `text` shortened, escaped and in double quotes, as JSON would write it.
std::string quoted_text(std::string_view text, std::size_t max_bytes = kMaxShownChars);

// A number as %g writes it: 0.1, 1e+12, 45.
std::string format_number(double value);

}  // namespace cgw::scene_io
