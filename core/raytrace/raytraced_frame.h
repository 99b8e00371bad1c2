// A frame drawn by the ray tracer (ray_tracer.h): its primary rays, its anti-aliasing and the
// per-pixel records the heat maps show.
//   primary=visibility  each pixel centre's hit is the visibility stage's (the surface buffer:
//                       polygon, position, interpolated normal, the texturing stage's texel)
//   primary=cast        an eye ray through each sample, cast through the world-space caster
//                       (window point -> eye ray as the exact shading reference makes it, clipped
//                       to [near, far] as visibility clips); textured hits read the texture with
//                       the pixel's footprint (divided by n for n x n samples)
//   aa=uniform          n x n cast samples at the centres of a regular grid in the pixel
//   aa=adaptive         Whitted's: rays through the pixel corners (shared with the neighbours);
//                       where the four differ by more than the threshold in a channel, the square
//                       is split into four (five new rays) up to max-level times; a square's
//                       colour is the mean of its corners'
#pragma once

#include <cstdint>
#include <glm/glm.hpp>
#include <memory>
#include <vector>

#include "illumination/illumination_model.h"
#include "pipeline/screen_scene.h"
#include "raytrace/ray_tracer.h"
#include "shading/surface_buffer.h"
#include "texture/textured_render.h"
#include "visibility/frame.h"

namespace cgw {

struct RaytracedFrame {
  int width = 0, height = 0;
  std::vector<glm::vec3> color;      // linear RGB
  std::vector<std::uint32_t> rays;   // rays of every kind cast for the pixel
  std::vector<std::uint32_t> depth;  // the deepest bounce reached, + 1 (0: nothing hit)
  RaytraceCounts counts;
  std::uint64_t triangles = 0;  // in the caster
  double build_ms = 0.0;        // the caster (and its shadow rays) built
  double trace_ms = 0.0;        // every ray of the frame (median of the repeats)
};

// What the tracer reads of the frame. All must outlive the call.
struct RaytraceInput {
  const Scene& scene;
  const ScreenScene& screen;
  const VisibilityFrame& visible;
  const SurfaceBuffer* surface = nullptr;          // needed by primary=visibility
  const TexturedFrame* textured = nullptr;         // the texturing stage's texels, if any
  const std::vector<Texture>* textures = nullptr;  // the scene's, for secondary hits
  FilterChoice filter;                             // how they are filtered
  const IlluminationModel& model;
  Lighting lighting;  // the frame's lights; `shadow` is the shadow stage's (used by shadows=stage)
};

RaytracedFrame raytrace_frame(const RaytraceInput& input, const RaytraceSettings& settings,
                              int repeat = 1);

// Every ray the frame asks of the caster, one pixel centre after another (no anti-aliasing, one
// thread), for timing the same rays through another caster (workbench povray's Embree rate).
std::vector<LoggedRay> raytrace_rays(const RaytraceInput& input, const RaytraceSettings& settings);

// The ray tree of pixel (x, y), traced as raytrace_frame() traces it (without anti-aliasing: the
// pixel centre's tree).
RayTree trace_pixel(const RaytraceInput& input, const RaytraceSettings& settings, int x, int y);

}  // namespace cgw
