// Ray casting, brute force (the family's reference):
//  1. for each pixel, cast the ray from the eye through the pixel centre;
//  2. intersect it with every polygon: the ray meets the polygon when its sample lies inside the
//     polygon's projection (the shared fill rule) and then hits the plane at a distance found in
//     double precision from the eye-space plane equation;
//  3. the nearest hit (tie: lower id) gives the pixel its polygon; no hit gives background.
// Trace: one step per ray, with its number of hits and the id it found.
#include <limits>

#include "common/cancel.h"
#include "common/progress.h"
#include "pipeline/ray_depth.h"
#include "visibility/registry.h"

namespace cgw {
namespace {

class RayCast final : public VisibilityAlgorithm {
 public:
  VisibilityFrame run(const ScreenScene& scene, Trace* trace) const override {
    VisibilityFrame frame(scene.width(), scene.height());
    const ViewTransform& vt = scene.view;
    std::uint64_t rays = 0, tests = 0, hits = 0;
    for (int j = 0; j < frame.height; ++j) {
      throw_if_cancelled();
      report_progress([&](double seconds) {
        const double left = j > 0 ? seconds * (frame.height - j) / j : 0.0;
        return "raycast: row " + std::to_string(j) + " of " + std::to_string(frame.height) +
               " after " + std::to_string(static_cast<long>(seconds)) + " s, about " +
               std::to_string(static_cast<long>(left)) + " s left (every ray tests all " +
               std::to_string(scene.polygons.size()) +
               " polygons; raycast-kdtree casts the same rays through a tree)";
      });
      for (int i = 0; i < frame.width; ++i) {
        const EyeRay ray = sample_ray(vt, i, j);
        ++rays;
        double best = std::numeric_limits<double>::infinity();
        PolygonId best_id = kBackgroundId;
        std::uint32_t hit_count = 0;
        for (const ScreenPolygon& poly : scene.polygons) {
          ++tests;
          // The bounding box rejects cheaply; it never changes the answer of covers_sample().
          if (i < poly.col_begin || i >= poly.col_end || j < poly.row_begin || j >= poly.row_end) {
            continue;
          }
          if (!covers_sample(poly.edges, i, j)) continue;
          const double s = ray_depth(poly, ray);
          ++hit_count;
          if (best_id == kBackgroundId || depth_wins(s, poly.id, best, best_id)) {
            best = s;
            best_id = poly.id;
          }
        }
        const std::size_t at = frame.index(i, j);
        hits += hit_count;
        frame.depth_complexity[at] = hit_count;
        frame.ids[at] = best_id;
        if (best_id != kBackgroundId) {
          frame.depth[at] = static_cast<float>(eye_depth_to_window(vt, best));
        }
        if (tracing(trace)) [[unlikely]] {
          trace->record(
              {{"step", "ray"}, {"x", i}, {"y", j}, {"hits", hit_count}, {"id", best_id}});
        }
      }
    }
    CounterSet& c = frame.counters;
    c.set("visibility/rays", static_cast<double>(rays));
    c.set("visibility/ray_polygon_tests", static_cast<double>(tests));
    c.set("visibility/hits", static_cast<double>(hits));
    return frame;
  }
};

}  // namespace

VisibilityAlgorithmInfo raycast_info() {
  return {.name = "raycast",
          .summary =
              "ray casting, brute force: every pixel's ray against every polygon, double precision "
              "(the reference)",
          .is_reference = true,
          .create = [](const OptionValues&) { return std::make_unique<RayCast>(); }};
}

}  // namespace cgw
