// Reading one level of a texture: nearest and bilinear lookups (OpenGL 4.6 section 8.14.2,
// equations 8.9-8.11), with the texture's wrap modes applied to every texel index. These two
// functions are the only place where texels are read during filtering; each counts its fetches.
#pragma once

#include <cstdint>

#include <glm/glm.hpp>

#include "texture/texture.h"

namespace cgw {

struct FetchCount {
  std::uint64_t texels = 0;
};

glm::vec4 fetch_texel(const TextureLevel& level, const TextureSampling& sampling, int i, int j,
                      FetchCount& count);

// u, v in normalised coordinates: i = floor(u w).
glm::vec4 sample_nearest(const TextureLevel& level, const TextureSampling& sampling, glm::dvec2 uv,
                         FetchCount& count);
// i0 = floor(u w - 1/2), i1 = i0 + 1, weight frac(u w - 1/2); likewise for v.
glm::vec4 sample_bilinear(const TextureLevel& level, const TextureSampling& sampling,
                          glm::dvec2 uv, FetchCount& count);

}  // namespace cgw
