// Z-buffer (the course's point sorting, one polygon at a time):
//  1. clear the depth buffer to "far" and the frame buffer to the background;
//  2. for each polygon, for each pixel whose centre it covers (fill rule: raster/sampling.h),
//     compute the polygon's depth d at the pixel centre from its plane;
//  3. if d is nearer than the stored depth (tie: lower id), store d and the polygon's id.
// The plane is evaluated in double and rounded once into the chosen depth format
// (raster/depth_format.h); low-precision formats lose depth order where surfaces are closer
// than one depth step, which is the measured z-fighting of docs/visibility.md.
// Trace: every fragment in drawing order, with its stored depth and whether it was written.
#include <algorithm>
#include <array>
#include <limits>

#include "common/bands.h"
#include "common/cancel.h"
#include "raster/depth_format.h"
#include "raster/edge_stepper.h"
#include "visibility/registry.h"

namespace cgw {
namespace {

struct DrawCounts {
  std::uint64_t fragments = 0, depth_writes = 0, depth_ties = 0;
};

// Steps 2 and 3 for the rows [row_lo, row_hi): every polygon in id order, so a band of rows
// gets the same answer whichever thread draws it.
// kTraced is a template parameter so that the untraced loop has no trace code in it at all:
// recording off costs nothing.
template <typename Format, bool kTraced>
DrawCounts draw_rows(const ScreenScene& scene, int row_lo, int row_hi, VisibilityFrame& frame,
                     std::vector<typename Format::Key>& depth, Trace* trace) {
  using Key = typename Format::Key;
  DrawCounts n;
  std::vector<PixelSpan> spans;
  PolygonSpanWalker walker;
  const std::size_t width = static_cast<std::size_t>(scene.width());
  for (const ScreenPolygon& poly : scene.polygons) {
    throw_if_cancelled();
    const int j_begin = std::max(poly.row_begin, row_lo);
    const int j_end = std::min(poly.row_end, row_hi);
    if (j_begin >= j_end) continue;
    // Crossings stepped exactly from row to row: the spans of covered_spans(), no division.
    walker.reset(poly.edges, j_begin, scene.height());
    const PolygonId id = poly.id;
    for (int j = j_begin; j < j_end; ++j) {
      spans.clear();
      walker.next_row(j, scene.width(), spans);
      const double row_depth = poly.depth.dzdy * (j + 0.5) + poly.depth.z0;
      const std::size_t row = static_cast<std::size_t>(j) * width;
      Key* const depth_row = depth.data() + row;
      PolygonId* const id_row = frame.ids.data() + row;
      std::uint32_t* const complexity_row = frame.depth_complexity.data() + row;
      for (const PixelSpan& span : spans) {
        n.fragments += static_cast<std::uint64_t>(span.end - span.begin);
        for (int i = span.begin; i < span.end; ++i) {
          // The plane at the pixel centre, as DepthPlane::at_pixel_centre (same terms, same order).
          const Key z = Format::encode(poly.depth.dzdx * (i + 0.5) + row_depth);
          ++complexity_row[i];
          const Key stored = depth_row[i];
          n.depth_ties += z == stored;  // the cleared value is never a fragment's depth
          const bool wins = depth_wins(z, id, stored, id_row[i]);
          if (wins) {
            depth_row[i] = z;
            id_row[i] = id;
            ++n.depth_writes;
          }
          if constexpr (kTraced) {
            trace->record({{"step", "fragment"}, {"id", id}, {"x", i}, {"y", j},
                           {"z", Format::decode(z)}, {"written", wins}});
          }
        }
      }
    }
  }
  return n;
}

template <typename Format>
VisibilityFrame draw_polygons(const ScreenScene& scene, int threads, Trace* trace) {
  using Key = typename Format::Key;
  VisibilityFrame frame(scene.width(), scene.height());
  // Cleared to the largest key with the background id: every fragment is nearer than that.
  std::vector<Key> depth(frame.pixel_count(), std::numeric_limits<Key>::max());
  // A trace is one sequence of steps, so it is drawn by one thread.
  const int bands = trace != nullptr ? 1 : std::clamp(threads, 1, std::max(frame.height, 1));
  std::vector<DrawCounts> counts(static_cast<std::size_t>(bands));
  run_in_bands(frame.height, bands, [&](int b, int lo, int hi) {
    counts[static_cast<std::size_t>(b)] =
        trace != nullptr ? draw_rows<Format, true>(scene, lo, hi, frame, depth, trace)
                         : draw_rows<Format, false>(scene, lo, hi, frame, depth, nullptr);
  });
  std::uint64_t fragments = 0, depth_writes = 0, depth_ties = 0;
  for (const DrawCounts& n : counts) {
    fragments += n.fragments, depth_writes += n.depth_writes, depth_ties += n.depth_ties;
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
  ZBuffer(DepthFormat format, int threads) : format_(format), threads_(threads) {}
  VisibilityFrame run(const ScreenScene& scene, Trace* trace) const override {
    switch (format_) {
      case DepthFormat::fixed24: return draw_polygons<FixedDepth<24>>(scene, threads_, trace);
      case DepthFormat::fixed16: return draw_polygons<FixedDepth<16>>(scene, threads_, trace);
      case DepthFormat::reversed: return draw_polygons<ReversedFloat32Depth>(scene, threads_, trace);
      case DepthFormat::float32: break;
    }
    return draw_polygons<Float32Depth>(scene, threads_, trace);
  }

 private:
  DepthFormat format_;
  int threads_;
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
                   {"float32", "fixed24", "fixed16", "reversed-z"}},
                  {"threads",
                   "threads drawing horizontal bands of the image (same image for any count)",
                   "1",
                   {"1", "2", "4", "8"}}};
  info.create = [](const OptionValues& options) {
    return std::make_unique<ZBuffer>(*depth_format_from_string(options.at("depth-format")),
                                     std::stoi(options.at("threads")));
  };
  return info;
}

}  // namespace cgw
