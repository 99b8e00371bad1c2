#include "texture/wrap.h"

#include <algorithm>

namespace cgw {
namespace {
int floor_mod(int a, int n) {
  const int r = a % n;
  return r < 0 ? r + n : r;
}
int mirror(int a) { return a >= 0 ? a : -(1 + a); }
}  // namespace

int wrap_texel(int i, int size, WrapMode mode) {
  switch (mode) {
    case WrapMode::repeat:
      return floor_mod(i, size);
    case WrapMode::mirrored_repeat:
      return (size - 1) - mirror(floor_mod(i, 2 * size) - size);
    case WrapMode::clamp_to_edge:
      return std::clamp(i, 0, size - 1);
    case WrapMode::clamp_to_border:
      return (i < 0 || i >= size) ? kBorderTexel : i;
  }
  return kBorderTexel;
}

}  // namespace cgw
