// Procedural test textures, all in linear light:
//   checker     cells x cells squares of color_a and color_b
//   grid        one-texel-per-64 lines (at least one texel) of color_a on color_b, cells per side
//   zone_plate  0.5 + 0.5 cos(pi r^2 / w): frequency rises with radius to 1/2 cycle per texel at
//               the edge, so every aliasing pattern shows as a false ring
//   text        a page of English in a 5x7 dot-matrix font (glyphs_5x7.h), cells lines per side,
//               word-wrapped to the width: thin strokes and fine detail across the lines
//   mip_levels  every mip level given, each filled with mip_level_color(k): which level was read
#pragma once

#include "scene/texture_desc.h"
#include "texture/texture.h"

namespace cgw {

// desc.procedural must not be `none`.
std::vector<TextureLevel> procedural_levels(const TextureDesc& desc);

}  // namespace cgw
