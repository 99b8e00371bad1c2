// llvmpipe's texture filtering timed on the scene, for the texture bench's scale section:
//   1. the GL peer's state and textures (gl_texture_setup.h), uploaded before the clock;
//   2. drawn into an sRGB8 framebuffer object (GL encodes on write), so its image reaches the
//      error measure in the same 8 bits as ours are measured in; read back with decoding off;
//   3. one untimed pass first (llvmpipe compiles its shader variant on the first draw), then
//      `repeat` timed frames: draw, glFinish, then the caller's `between_frames` (untimed: the
//      scale bench times its other renderers' frames there, so that all of them run in turns
//      under the same load on a shared machine); `warm_frames` untimed frames before each timed
//      one bring its texels back into the caches that the others' frames filled;
//   4. a filter too slow for whole frames (llvmpipe's anisotropic: minutes per 1024x768 frame)
//      is drawn on every n-th row only (`row_stride` n: rows j with j mod n = n / 2, one
//      scissored pass each), an even sample of the frame's rows; its rate is pixels drawn / time.
// llvmpipe's thread count is LP_NUM_THREADS (set_llvmpipe_threads before the first context).
#pragma once

#include <cstdint>
#include <functional>
#include <glm/glm.hpp>
#include <string>
#include <vector>

#include "common/options.h"
#include "pipeline/screen_scene.h"
#include "scene/scene.h"
#include "texture/texture.h"

namespace cgw::gl {

struct GlTimingOptions {
  int repeat = 3;
  int row_stride = 1;   // 1: whole frames
  int warm_frames = 0;  // untimed frames right before each timed one (its texels back in cache)
};

struct GlTexturedTiming {
  int width = 0, height = 0;
  std::vector<glm::vec3> linear;        // GL's colour, decoded from sRGB8
  std::vector<std::uint8_t> covered;    // 1 where GL drew a textured polygon (drawn rows only)
  std::vector<std::uint8_t> row_drawn;  // per row: 1 if it was drawn
  std::vector<double> frame_ms;         // per timed frame: the draw calls and glFinish
  std::uint64_t samples = 0;            // textured pixels per frame
  std::string renderer;
};

// `filter` and `options` as for draw_textured_gl. Throws std::runtime_error when GL lacks what
// is needed (glClipControl, framebuffer objects, sRGB colour buffers).
// `between_frames` runs after each timed frame, untimed; it must not draw with GL.
GlTexturedTiming time_textured_gl(const Scene& scene, const ScreenScene& screen,
                                  const std::vector<Texture>& textures, const std::string& filter,
                                  const OptionValues& options, const GlTimingOptions& timing,
                                  const std::function<void()>& between_frames = {});

}  // namespace cgw::gl
