// Z-buffer (the course's point sorting, one polygon at a time):
//  1. clear the depth buffer to "far" and the frame buffer to the background;
//  2. for each polygon, for each pixel whose centre it covers (fill rule: raster/sampling.h),
//     compute the polygon's depth d at the pixel centre from its plane;
//  3. if d is nearer than the stored depth (tie: lower id), store d and the polygon's id.
// The plane is evaluated in double and rounded once into the chosen depth format
// (raster/depth_format.h); low-precision formats lose depth order where surfaces are closer
// than one depth step, which is the measured z-fighting of docs/visibility.md.
// Trace: every fragment in drawing order, with its stored depth and whether it was written.
#include <array>
#include <limits>

#include "raster/depth_format.h"
#include "visibility/registry.h"

namespace cgw {
namespace {

template <typename Format>
VisibilityFrame draw_polygons(const ScreenScene& scene, Trace* trace) {
  using Key = typename Format::Key;
  VisibilityFrame frame(scene.width(), scene.height());
  std::vector<Key> depth(frame.pixel_count(), std::numeric_limits<Key>::max());
  std::uint64_t fragments = 0, depth_writes = 0, depth_ties = 0;
  std::vector<PixelSpan> spans;
  std::vector<std::int64_t> scratch;
  for (const ScreenPolygon& poly : scene.polygons) {
    for (int j = poly.row_begin; j < poly.row_end; ++j) {
      spans.clear();
      covered_spans(poly.edges, j, scene.width(), spans, scratch);
      for (const PixelSpan& span : spans) {
        for (int i = span.begin; i < span.end; ++i) {
          const std::size_t at = frame.index(i, j);
          const Key z = Format::encode(poly.depth.at_pixel_centre(i, j));
          ++fragments;
          ++frame.depth_complexity[at];
          const bool empty = frame.ids[at] == kBackgroundId;
          depth_ties += !empty && z == depth[at];
          const bool wins = empty || depth_wins(z, poly.id, depth[at], frame.ids[at]);
          if (wins) {
            depth[at] = z;
            frame.ids[at] = poly.id;
            ++depth_writes;
          }
          if (trace != nullptr) [[unlikely]] {
            trace->record({{"step", "fragment"}, {"id", poly.id}, {"x", i}, {"y", j},
                           {"z", Format::decode(z)}, {"written", wins}});
          }
        }
      }
    }
  }
  for (std::size_t k = 0; k < frame.pixel_count(); ++k) {
    if (frame.ids[k] != kBackgroundId) frame.depth[k] = Format::decode(depth[k]);
  }
  std::uint64_t covered = 0;
  for (PolygonId id : frame.ids) covered += id != kBackgroundId;
  const double per_pixel = covered > 0 ? 1.0 / static_cast<double>(covered) : 0.0;
  CounterSet& c = frame.counters;
  c.set("visibility/fragments", static_cast<double>(fragments));
  c.set("visibility/depth_tests", static_cast<double>(fragments));
  c.set("visibility/depth_writes", static_cast<double>(depth_writes));
  c.set("visibility/depth_ties", static_cast<double>(depth_ties));
  c.set("visibility/depth_complexity", static_cast<double>(fragments) * per_pixel);
  c.set("visibility/overdraw", static_cast<double>(depth_writes) * per_pixel);
  c.set("visibility/memory_bytes",
        static_cast<double>(frame.pixel_count() * (sizeof(Key) + sizeof(PolygonId))));
  return frame;
}

class ZBuffer final : public VisibilityAlgorithm {
 public:
  explicit ZBuffer(DepthFormat format) : format_(format) {}
  VisibilityFrame run(const ScreenScene& scene, Trace* trace) const override {
    switch (format_) {
      case DepthFormat::fixed24: return draw_polygons<FixedDepth<24>>(scene, trace);
      case DepthFormat::fixed16: return draw_polygons<FixedDepth<16>>(scene, trace);
      case DepthFormat::reversed: return draw_polygons<ReversedFloat32Depth>(scene, trace);
      case DepthFormat::float32: break;
    }
    return draw_polygons<Float32Depth>(scene, trace);
  }

 private:
  DepthFormat format_;
};

}  // namespace

VisibilityAlgorithmInfo zbuffer_info() {
  VisibilityAlgorithmInfo info;
  info.name = "zbuffer";
  info.summary = "z-buffer: per-polygon rasterisation, a depth test per pixel centre in a chosen "
                 "depth format";
  info.exact = false;  // depth is rounded to the buffer's format before it is compared
  info.options = {{"depth-format",
                   "how depth is stored: float32, fixed24/fixed16 (unsigned normalised integers), "
                   "reversed-z (1 - z as float32)",
                   "float32",
                   {"float32", "fixed24", "fixed16", "reversed-z"}}};
  info.create = [](const OptionValues& options) {
    return std::make_unique<ZBuffer>(*depth_format_from_string(options.at("depth-format")));
  };
  return info;
}

}  // namespace cgw
