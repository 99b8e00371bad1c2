// Procedural test textures, all in linear light:
//   checker     cells x cells squares of color_a and color_b
//   grid        one-texel-per-64 lines (at least one texel) of color_a on color_b, cells per side
//   zone_plate  0.5 + 0.5 cos(pi r^2 / w): frequency rises with radius to 1/2 cycle per texel at
//               the edge, so every aliasing pattern shows as a false ring
//   text        lines of pseudo-glyphs (5x7 dot patterns chosen by a hash), cells lines per side:
//               text-like edges without a font
//   mip_levels  every mip level given, each filled with mip_level_color(k): which level was read
#pragma once

#include "scene/texture_desc.h"
#include "texture/texture.h"

namespace cgw {

// desc.procedural must not be `none`.
std::vector<TextureLevel> procedural_levels(const TextureDesc& desc);

}  // namespace cgw
