// Texel addressing: the one wrap function every filter uses, at every level.
// OpenGL 4.6 section 8.14.2 (table 8.20) / Vulkan 1.3 "Wrapping Operation", applied to integer
// texel coordinates i (after floor), so nearest and linear filtering wrap the same way:
//   repeat           mod(i, size)
//   mirrored_repeat  (size - 1) - mirror(mod(i, 2 size) - size),  mirror(a) = a >= 0 ? a : -(1 + a)
//   clamp_to_edge    clamp(i, 0, size - 1)
//   clamp_to_border  i outside [0, size) reads the border colour
#pragma once

#include "scene/texture_desc.h"

namespace cgw {

inline constexpr int kBorderTexel = -1;  // wrap_texel's answer for "read the border colour"

int wrap_texel(int i, int size, WrapMode mode);

}  // namespace cgw
