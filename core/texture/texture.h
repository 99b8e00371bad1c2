// A texture as the filters see it: texel levels in linear light (RGBA, float), level 0 the base.
// 8-bit sRGB files are decoded to linear when loaded, so every filter averages light, not codes.
// Most textures carry only the base level; mip-mapping filters build the rest
// (mip_pyramid.h). A texture may instead carry all its levels (the colour-coded mip texture),
// and those are then used as given.
#pragma once

#include <cstddef>
#include <glm/glm.hpp>
#include <string>
#include <vector>

#include "common/huge_pages.h"
#include "scene/scene.h"

namespace cgw {

struct TextureLevel {
  int width = 0;
  int height = 0;
  // Row-major, row 0 at v = 0. On huge pages when large: filters read them scattered (a pixel
  // near the horizon jumps texels), and a 2048² level spans 16,384 pages of 4 KiB but 32 of 2 MiB.
  HugePageVector<glm::vec4> texels;

  TextureLevel() = default;
  TextureLevel(int w, int h, glm::vec4 fill = glm::vec4(0.0f))
      : width(w), height(h), texels(std::size_t(w) * std::size_t(h), fill) {}
  glm::vec4& at(int i, int j) {
    return texels[std::size_t(j) * std::size_t(width) + std::size_t(i)];
  }
  const glm::vec4& at(int i, int j) const {
    return texels[std::size_t(j) * std::size_t(width) + std::size_t(i)];
  }
  std::size_t bytes() const { return texels.size() * sizeof(glm::vec4); }
};

struct Texture {
  std::string name;
  TextureColorSpace color_space = TextureColorSpace::srgb;  // of the source; texels are linear
  TextureSampling sampling;                                 // wrap modes, border colour
  std::vector<TextureLevel> levels;                         // [0] = base; more only if given
  bool levels_given() const { return levels.size() > 1; }
  const TextureLevel& base() const { return levels.front(); }
};

}  // namespace cgw
