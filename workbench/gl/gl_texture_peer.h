// The texture family's independent check: OpenGL (Mesa llvmpipe through OSMesa) draws the same
// textured scene with its own texture unit set up like one of our filters: the same texels
// (our levels uploaded as RGBA32F, so only the filtering differs), the same wrap modes, border
// colour, LOD bias and clamps, GL_NEAREST / GL_LINEAR / the four mip-map modes / anisotropic.
// The result is GL's linear colour in 8 bits (UNORM framebuffer), per pixel.
#pragma once

#include <cstdint>
#include <glm/glm.hpp>
#include <string>
#include <vector>

#include "common/options.h"
#include "pipeline/screen_scene.h"
#include "scene/scene.h"
#include "texture/texture.h"

namespace cgw::gl {

struct GlTexturedImage {
  int width = 0, height = 0;
  std::vector<glm::u8vec3> rgb;       // row 0 at the top, linear values in 8 bits
  std::vector<std::uint8_t> covered;  // 1 where GL drew a textured polygon
  std::string renderer;
};

// The filters GL can stand in for: nearest, bilinear, the four mip modes, aniso.
bool gl_has_filter(const std::string& filter);

// `filter` and `options` as for our registry (options complete, e.g. from resolve_options).
// Throws std::runtime_error when GL lacks what is needed.
GlTexturedImage draw_textured_gl(const Scene& scene, const ScreenScene& screen,
                                 const std::vector<Texture>& textures, const std::string& filter,
                                 const OptionValues& options);

}  // namespace cgw::gl
