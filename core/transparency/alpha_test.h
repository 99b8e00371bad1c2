// Alpha testing (cut-outs): whether a textured polygon's fragment at a pixel survives, decided
// before any depth comparison by its texture's alpha at the pixel centre, read through the
// frame's texture filter (the choice's, or the polygon's own in the scene) with the exact
// footprint there, as a GPU's alpha test sees the filtered alpha. So a mip-mapped filter
// averages a cut-out's alpha in the distance (thin leaves and fences thin out or vanish),
// where `nearest` keeps the texel's 0 or 1. Polygons without a texture always survive.
#pragma once

#include <vector>

#include "pipeline/screen_scene.h"
#include "texture/texture.h"
#include "texture/textured_render.h"
#include "transparency/layers.h"

namespace cgw {

FragmentTest alpha_test_of(const Scene& scene, const ScreenScene& screen,
                           const std::vector<Texture>& textures, double cutoff,
                           const FilterChoice& filter);

}  // namespace cgw
