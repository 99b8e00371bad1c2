// Texel addressing: the one wrap function every filter uses, at every level.
// OpenGL 4.6 section 8.14.2 (table 8.20) / Vulkan 1.3 "Wrapping Operation", applied to integer
// texel coordinates i (after floor), so nearest and linear filtering wrap the same way:
//   repeat           mod(i, size)
//   mirrored_repeat  (size - 1) - mirror(mod(i, 2 size) - size),  mirror(a) = a >= 0 ? a : -(1 + a)
//   clamp_to_edge    clamp(i, 0, size - 1)
//   clamp_to_border  i outside [0, size) reads the border colour
// Inline: every texel lookup calls it, so it must not cost a call.
#pragma once

#include <algorithm>
#include <cmath>

#include "scene/texture_desc.h"

namespace cgw {

inline constexpr int kBorderTexel = -1;  // wrap_texel's answer for "read the border colour"

namespace wrap_detail {
// mod(a, n) in [0, n): a mask for the power-of-two sizes (two's complement makes it exact for
// negative a too), a division otherwise.
inline int floor_mod(int a, int n) {
  if ((n & (n - 1)) == 0) return a & (n - 1);
  const int r = a % n;
  return r < 0 ? r + n : r;
}
inline int mirror(int a) { return a >= 0 ? a : -(1 + a); }
}  // namespace wrap_detail

inline int wrap_texel(int i, int size, WrapMode mode) {
  switch (mode) {
    case WrapMode::repeat:
      return wrap_detail::floor_mod(i, size);
    case WrapMode::mirrored_repeat:
      return (size - 1) - wrap_detail::mirror(wrap_detail::floor_mod(i, 2 * size) - size);
    case WrapMode::clamp_to_edge:
      return std::clamp(i, 0, size - 1);
    case WrapMode::clamp_to_border:
      return (i < 0 || i >= size) ? kBorderTexel : i;
  }
  return kBorderTexel;
}

// A footprint's centre x (texel units) moved to where its integer texel indices stay small and
// every texel it reads is the same: by whole periods into [0, period) for repeat (size) and
// mirrored_repeat (2 size), or for the clamp modes to within reach + 1 texels of the texture,
// beyond which every texel of a footprint of half-width `reach` is the same edge or border.
// A non-finite x is returned as it is (callers fall back).
inline double canonical_texel_centre(double x, int size, WrapMode mode, double reach) {
  if (!std::isfinite(x)) return x;
  switch (mode) {
    case WrapMode::repeat:
    case WrapMode::mirrored_repeat: {
      const double period = mode == WrapMode::repeat ? size : 2.0 * size;
      return x - period * std::floor(x / period);
    }
    case WrapMode::clamp_to_edge:
    case WrapMode::clamp_to_border:
      return std::clamp(x, -(reach + 1.0), size + reach);
  }
  return x;
}

// wrap_texel of i and of i + 1, the pair a linear lookup reads: one modulo for repeat.
inline void wrap_texel_pair(int i, int size, WrapMode mode, int& w0, int& w1) {
  if (mode == WrapMode::repeat) {
    w0 = wrap_detail::floor_mod(i, size);
    w1 = w0 + 1 == size ? 0 : w0 + 1;
    return;
  }
  w0 = wrap_texel(i, size, mode);
  w1 = wrap_texel(i + 1, size, mode);
}

}  // namespace cgw
