// Exact integer helpers for the fixed-point sampling grid.
#pragma once

#include <cstdint>

namespace cgw {

// floor(a / b) and ceil(a / b) for b > 0 (C++ integer division truncates toward zero).
inline std::int64_t floor_div(std::int64_t a, std::int64_t b) {
  std::int64_t q = a / b;
  if ((a % b != 0) && (a < 0)) --q;
  return q;
}
inline std::int64_t ceil_div(std::int64_t a, std::int64_t b) { return -floor_div(-a, b); }

}  // namespace cgw
