// The steps of the GL texture peer that the plain draw (gl_texture_peer.cpp) and the timed draw
// (gl_texture_timing.cpp) share; each needs a current OSMesa context. Internal to workbench/gl.
#pragma once

#include <map>
#include <string>
#include <vector>

#include "common/options.h"
#include "pipeline/screen_scene.h"
#include "scene/scene.h"
#include "texture/texture.h"

namespace cgw::gl {

struct GlFilterSetup {
  int min, mag;  // GL_TEXTURE_MIN_FILTER, GL_TEXTURE_MAG_FILTER
  bool mipmapped;
};
// nullptr when GL has no counterpart for the filter.
const GlFilterSetup* find_gl_filter(const std::string& filter);

// Clip control (upper-left origin, as our window space), viewport, depth test, the scene's
// projection, texturing on. Throws std::runtime_error when GL lacks glClipControl.
void set_up_textured_state(const ScreenScene& screen);
// Every texture the scene's visible polygons use, uploaded as RGBA32F with its parameters: GL
// texture names by scene texture index.
std::map<int, unsigned> upload_scene_textures(const Scene& scene, const ScreenScene& screen,
                                              const std::vector<Texture>& textures,
                                              const GlFilterSetup& setup, const std::string& filter,
                                              const OptionValues& options);
void draw_textured_polygons(const Scene& scene, const ScreenScene& screen,
                            const std::map<int, unsigned>& names);
void delete_textures(const std::map<int, unsigned>& names);

}  // namespace cgw::gl
