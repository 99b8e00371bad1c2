// The shading family: where the illumination equation is evaluated and how the result spreads
// over a polygon (the notes' flat, Gouraud and Phong shading), after visibility, from the surface
// buffer. Every method asks the same illumination model (illumination/illumination_model.h):
//   unlit    the polygon's own colour (or its texel), no light: what visibility alone shows
//   flat     once per polygon, at its centroid with its plane normal
//   gouraud  once per vertex with the vertex normal; colours interpolated across the triangles
//   phong    normals interpolated and renormalised; once per pixel
//   exact    the reference: per pixel, in double precision, at the eye ray's exact hit on the
//            analytic surface a polygon tessellates (scene "surfaces"), with that surface's
//            exact normal; elsewhere as phong
#pragma once

#include <cstdint>
#include <functional>
#include <glm/glm.hpp>
#include <memory>
#include <string>
#include <vector>

#include "common/bands.h"
#include "common/options.h"
#include "family/registry.h"
#include "illumination/illumination_model.h"
#include "pipeline/screen_scene.h"
#include "shading/surface_buffer.h"
#include "visibility/frame.h"

namespace cgw {

struct ShadingContext {
  const Scene& scene;
  const ScreenScene& screen;
  const VisibilityFrame& visible;
  const SurfaceBuffer* surface = nullptr;  // null for methods that do not need one (unlit)
  const IlluminationModel& model;
  const Lighting& lighting;
  // Texturing's result (linear RGB) and where it applies; null when nothing is textured.
  const std::vector<glm::vec3>* texel = nullptr;
  const std::vector<std::uint8_t>* textured = nullptr;
  std::string
      illumination_name;  // the model's registry name ("blinn"), for peers that draw one model only
};

struct ShadedFrame {
  int width = 0, height = 0;
  std::vector<glm::vec3> color;  // linear RGB, not clamped; the background where nothing is seen
  std::vector<std::uint32_t> lights;  // lights that reached the pixel's evaluation(s)
  IlluminationCounts counts;
  std::uint64_t polygons_lit = 0;  // flat: polygons evaluated
  std::uint64_t vertices_lit = 0;  // gouraud: vertices evaluated
  std::uint64_t pixels_lit = 0;    // phong, exact: pixels evaluated
  std::uint64_t exact_hits = 0;    // exact: pixels whose ray met the analytic surface
  std::uint64_t exact_fallbacks =
      0;  // exact: ray missed it near the silhouette (closest point used)
};

class ShadingMethod {
 public:
  virtual ~ShadingMethod() = default;
  virtual ShadedFrame shade(const ShadingContext& context) const = 0;
};

struct ShadingInfo {
  std::string name;
  std::string summary;
  bool is_reference = false;
  bool needs_surface = true;  // reads the surface buffer
  std::vector<OptionSpec> options = {};
  std::function<std::unique_ptr<ShadingMethod>(const OptionValues&)> create = {};
  bool independent_peer = false;  // another implementation (OpenGL), registered from outside core
};

using ShadingRegistry = Registry<ShadingInfo>;

ShadingInfo unlit_shading_info();
ShadingInfo flat_shading_info();
ShadingInfo gouraud_shading_info();
ShadingInfo phong_shading_info();
ShadingInfo exact_shading_info();

// Shared by the methods.
ShadedFrame blank_shaded_frame(const ShadingContext& context);

// What one band of rows counts; summed into the frame afterwards.
struct BandCounts {
  IlluminationCounts counts;
  std::uint64_t pixels_lit = 0, exact_hits = 0, exact_fallbacks = 0;
};
// The per-pixel methods' last step: the illumination equation at pixel k for the point p with
// unit normal n (facing the eye), with the pixel's reflectance; writes its colour and lights.
void light_pixel(const ShadingContext& c, ShadedFrame& f, std::size_t k, const glm::dvec3& p,
                 const glm::dvec3& n, BandCounts& counts);
// The surface buffer's interpolated normal at pixel k renormalised (the plane's where it vanishes).
glm::dvec3 unit_normal(const SurfaceBuffer& s, std::size_t k, BandCounts& counts);

// The `threads` option of the per-pixel methods (rows in bands, one thread each).
OptionSpec threads_option();
int threads_from(const std::string& owner, const OptionValues& values);

// per_pixel(k, i, j, counts) for every pixel that sees a polygon, in `threads` bands of rows.
template <typename PerPixel>
void for_each_covered_pixel(const ShadingContext& c, ShadedFrame& f, int threads,
                            PerPixel&& per_pixel) {
  std::vector<BandCounts> bands(std::size_t(std::max(threads, 1)));
  run_in_bands(f.height, threads, [&](int band, int row_begin, int row_end) {
    BandCounts& counts = bands[std::size_t(band)];
    for (int j = row_begin; j < row_end; ++j) {
      for (int i = 0; i < f.width; ++i) {
        const std::size_t k = c.visible.index(i, j);
        const PolygonId id = c.visible.ids[k];
        if (id == kBackgroundId || id > c.scene.polygons.size()) continue;
        per_pixel(k, i, j, counts);
      }
    }
  });
  for (const BandCounts& b : bands) {
    f.counts += b.counts;
    f.pixels_lit += b.pixels_lit, f.exact_hits += b.exact_hits,
        f.exact_fallbacks += b.exact_fallbacks;
  }
}
// The polygon's reflectance (its material, else the default made from its colour).
Reflectance polygon_reflectance(const Scene& scene, const Polygon& polygon);
// The same at a pixel, with a texel in place of Ka and Kd where the pixel is textured.
Reflectance pixel_reflectance(const ShadingContext& context, std::size_t pixel,
                              const Polygon& polygon);

}  // namespace cgw
