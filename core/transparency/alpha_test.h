// Alpha testing (cut-outs): whether a textured polygon's fragment at a pixel survives, decided
// before any depth comparison by its texture's alpha at the pixel centre (level 0, the texel the
// centre's uv falls in, the polygon's wrap modes). Polygons without a texture always survive.
#pragma once

#include <vector>

#include "pipeline/screen_scene.h"
#include "texture/texture.h"
#include "transparency/layers.h"

namespace cgw {

FragmentTest alpha_test_of(const Scene& scene, const ScreenScene& screen,
                           const std::vector<Texture>& textures, double cutoff);

}  // namespace cgw
