// Z-buffer (the course's point sorting, one polygon at a time):
//  1. clear the depth buffer to "far" and the frame buffer to the background;
//  2. for each polygon, for each pixel whose centre it covers (fill rule: raster/sampling.h),
//     compute the polygon's depth d at the pixel centre from its plane;
//  3. if d is nearer than the stored depth (tie: lower id), store d and the polygon's id.
// Depth is stored as float32; the plane is evaluated in double and rounded once.
// Trace: every fragment in drawing order, with its depth and whether it was written.
#include <limits>

#include "visibility/registry.h"

namespace cgw {
namespace {

class ZBuffer final : public VisibilityAlgorithm {
 public:
  VisibilityFrame run(const ScreenScene& scene, Trace* trace) const override {
    VisibilityFrame frame(scene.width(), scene.height());
    std::uint64_t fragments = 0, depth_writes = 0;
    std::vector<PixelSpan> spans;
    std::vector<std::int64_t> scratch;
    for (const ScreenPolygon& poly : scene.polygons) {
      for (int j = poly.row_begin; j < poly.row_end; ++j) {
        spans.clear();
        covered_spans(poly.edges, j, scene.width(), spans, scratch);
        for (const PixelSpan& span : spans) {
          for (int i = span.begin; i < span.end; ++i) {
            const std::size_t at = frame.index(i, j);
            const float z = static_cast<float>(poly.depth.at_pixel_centre(i, j));
            ++fragments;
            ++frame.depth_complexity[at];
            const bool empty = frame.ids[at] == kBackgroundId;
            const bool wins = empty || depth_wins(z, poly.id, frame.depth[at], frame.ids[at]);
            if (wins) {
              frame.depth[at] = z;
              frame.ids[at] = poly.id;
              ++depth_writes;
            }
            if (trace != nullptr) [[unlikely]] {
              trace->record({{"step", "fragment"}, {"id", poly.id}, {"x", i}, {"y", j},
                             {"z", z}, {"written", wins}});
            }
          }
        }
      }
    }
    std::uint64_t covered = 0;
    for (PolygonId id : frame.ids) covered += id != kBackgroundId;
    const double per_pixel = covered > 0 ? 1.0 / static_cast<double>(covered) : 0.0;
    CounterSet& c = frame.counters;
    c.set("visibility/fragments", static_cast<double>(fragments));
    c.set("visibility/depth_tests", static_cast<double>(fragments));
    c.set("visibility/depth_writes", static_cast<double>(depth_writes));
    c.set("visibility/pixels_covered", static_cast<double>(covered));
    c.set("visibility/depth_complexity", static_cast<double>(fragments) * per_pixel);
    c.set("visibility/overdraw", static_cast<double>(depth_writes) * per_pixel);
    return frame;
  }
};

}  // namespace

VisibilityAlgorithmInfo zbuffer_info() {
  return {"zbuffer", "z-buffer: per-polygon rasterisation, float32 depth test per pixel centre",
          false, false, {}, [](const OptionValues&) { return std::make_unique<ZBuffer>(); }};
}

}  // namespace cgw
