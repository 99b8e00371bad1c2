// One reading of the numbers a user types (command-line flags, algorithm options, list items):
// plain decimal only, the whole text used, the value finite and inside a stated range. No hex
// ("0x10"), no "nan" or "inf", no trailing characters ("1e7x"), no leading spaces or '+'.
// Everything that reads a number from a person goes through these, so every flag of every
// command refuses the same inputs with the same kind of message.
#pragma once

#include <cstdint>
#include <string>
#include <string_view>

namespace cgw {

// `what` names the input in the message ("--repeat", "--sizes item", "zbuffer: --threads").
// Throws UsageError: "<what> <text>: expected a whole number in [lo, hi]".
std::int64_t parse_whole_number(std::string_view text, const std::string& what, std::int64_t lo,
                                std::int64_t hi);

// A real number such as 0.5, 1e-3 or 2e6. Throws UsageError: "<what> <text>: expected a number in
// [lo, hi]".
double parse_real_number(std::string_view text, const std::string& what, double lo, double hi);

// A real number that must be whole, written either way ("1000000" or "1e6").
std::int64_t parse_count(std::string_view text, const std::string& what, std::int64_t lo,
                         std::int64_t hi);

// How a number is written in a range message: integers without a fraction, others shortest.
std::string number_text(double value);

}  // namespace cgw
