// Colouring the visible pixels of a scene with its textures, the same way for every filter:
//   1. visibility (any algorithm; its id buffer) says which polygon each pixel sees,
//   2. the polygon's SurfaceMapping gives uv and its derivatives at the pixel centre,
//   3. the filter samples the polygon's texture (timed: only this step),
//   4. the texel combines with the polygon's colour (replace, decal, modulate).
// The truth (supersampled_truth.h) follows steps 1, 2 and 4 with its own step 3.
#pragma once

#include <cstdint>
#include <glm/glm.hpp>
#include <string>
#include <vector>

#include "measure/counters.h"
#include "pipeline/screen_scene.h"
#include "scene/scene.h"
#include "texture/registry.h"
#include "texture/surface_mapping.h"
#include "texture/texture.h"
#include "visibility/frame.h"

namespace cgw {

struct TexturedFrame {
  int width = 0, height = 0;
  std::vector<glm::vec3> color;        // linear RGB; background where nothing is textured
  std::vector<std::uint8_t> textured;  // 1 where a textured polygon is seen
  std::vector<std::uint32_t> fetches;  // texels read for the pixel
  std::vector<float> lod;              // level of detail used (0 where none)
  CounterSet counters;                 // texture/samples, texture/texel_fetches, ...
  double sample_ms = 0.0;              // the filtering loop alone
  std::size_t index(int i, int j) const {
    return std::size_t(j) * std::size_t(width) + std::size_t(i);
  }
};

// The level of detail per pixel as counts for a heat map: tenths of a level, 1 added so that
// level 0 is not black (0: the pixel is not textured).
std::vector<std::uint32_t> lod_codes(const TexturedFrame& f);

// Where the derivatives come from: exact at the pixel centre (ours), or differences across the
// pixel's 2x2 quad as GPUs take them. Quads are aligned as in OpenGL's window coordinates, whose
// rows count up from the bottom of the image: a quad's rows are the image's last row and the one
// above it, and so on upwards (so with an odd height the top row is a quad of its own, its upper
// half above the image, as GPUs' helper pixels are). `quad_fine` takes d/dx along the pixel's own
// row of the quad and d/dy along its own column; `quad_coarse` takes both at the quad's lower-left
// pixel, the first in window coordinates, as Mesa's llvmpipe does (measured: with the upper-left
// pixel instead, nearest-mip-linear agreed with it on only 99.17% of a floor, with this on 100%).
// The quad forms exist to compare with OpenGL.
enum class Derivatives { analytic, quad_fine, quad_coarse };
std::string_view to_string(Derivatives d);
std::optional<Derivatives> derivatives_from_string(std::string_view name);

// What to filter with: `filter` set overrides every polygon's choice (a side-by-side run);
// empty uses each polygon's "filter" from the scene, else `fallback`.
struct FilterChoice {
  std::string filter;
  OptionValues options;
  std::string fallback = "trilinear";
  Derivatives derivatives = Derivatives::analytic;
  int threads = 1;  // threads sampling rows (handed out in chunks: the horizon's rows cost most)
};

inline constexpr int kMaxTextureThreads = 64;

// The per-polygon mappings, indexed by polygon id (empty for untextured or unseen polygons).
std::vector<std::optional<SurfaceMapping>> surface_mappings(const Scene& scene,
                                                            const ScreenScene& screen);

// A frame of the visibility frame's size: background colour, nothing textured, no counts.
TexturedFrame blank_textured_frame(const Scene& scene, const VisibilityFrame& visible);
TexturedFrame blank_textured_frame(const Scene& scene, int width, int height);

// Inline: every textured pixel calls it.
inline glm::vec3 combine(TextureCombine mode, const glm::vec3& surface, const glm::vec4& texel) {
  switch (mode) {
    case TextureCombine::replace:
      return glm::vec3(texel);
    case TextureCombine::modulate:
      return surface * glm::vec3(texel);
    case TextureCombine::decal:
      return glm::mix(surface, glm::vec3(texel), texel.a);
  }
  return glm::vec3(texel);
}

// The footprint at pixel (i, j) of an image `height` rows tall by the chosen derivatives; nullopt
// where the ray misses. Inline: the per-pixel step of every textured frame.
inline std::optional<Footprint> pixel_footprint(const SurfaceMapping& m, int i, int j, int height,
                                                Derivatives d) {
  std::optional<Footprint> f = m.at(i + 0.5, j + 0.5);
  if (!f || d == Derivatives::analytic) return f;
  const int qx = i & ~1;
  const int quad_bottom = height - 1 - ((height - 1 - j) & ~1), quad_top = quad_bottom - 1;
  const int row = d == Derivatives::quad_fine ? j : quad_bottom,
            column = d == Derivatives::quad_fine ? i : qx;
  const auto left = m.uv_at(qx + 0.5, row + 0.5), right = m.uv_at(qx + 1.5, row + 0.5);
  const auto top = m.uv_at(column + 0.5, quad_top + 0.5),
             bottom = m.uv_at(column + 0.5, quad_bottom + 0.5);
  if (!left || !right || !top || !bottom)
    return f;  // a quad across the horizon: keep the exact ones
  f->duv_dx = *right - *left;
  f->duv_dy = *bottom - *top;
  return f;
}

// Throws SceneError naming the polygon when its scene filter is unknown, UsageError for bad
// options given by the caller.
TexturedFrame render_textured(const Scene& scene, const ScreenScene& screen,
                              const VisibilityFrame& visible, const std::vector<Texture>& textures,
                              const FilterChoice& choice);
// The same stage after the surface buffer (the frame pipeline's): each pixel's footprint read
// from the buffer, so that its interpolation (perspective-correct or screen-affine) is the
// texture's too. With perspective interpolation and analytic derivatives the texels are the
// ones above, to the bit.
struct SurfaceBuffer;
TexturedFrame render_textured(const Scene& scene, const SurfaceBuffer& surface,
                              const std::vector<Texture>& textures, const FilterChoice& choice);

}  // namespace cgw
