// Turning a scene's texture description into texels: an image file read through OpenImageIO
// (8-bit and 16-bit files are sRGB unless the scene says "linear"; float files are linear), or a
// procedural pattern. Errors throw SceneError naming the scene file and the texture's place.
#pragma once

#include <glm/glm.hpp>
#include <string>
#include <vector>

#include "scene/scene.h"
#include "scene/scene_loader.h"
#include "texture/texture.h"

namespace cgw {

Texture make_texture(const TextureDesc& desc, const std::string& scene_source,
                     const SceneLimits& limits = {});
std::vector<Texture> make_scene_textures(const Scene& scene, const SceneLimits& limits = {});

// The colour that marks level k of the colour-coded mip texture (distinct for k < 16).
glm::vec4 mip_level_color(int level);

}  // namespace cgw
