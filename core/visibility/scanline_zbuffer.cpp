// Scanline z-buffer (扫描线Z-Buffer算法: the z-buffer with the course's four improvements):
//  1. build the polygon classification table and the edge classification table (改进二, 改进三):
//     each polygon and each edge is filed under the first scanline it crosses, each edge with its
//     exact crossing there and its increment from one scanline to the next;
//  2. for each scanline, top to bottom (改进一: the window is cut into scanlines, and the depth
//     buffer is one scanline long):
//     a. clear the scanline's depth buffer to "far" and its id buffer to the background;
//     b. update the active polygon table and the active edge table: add what starts on this
//        scanline, drop what ended, step the other edges' crossings (exact, integer);
//     c. pair each active polygon's crossings into its spans on the scanline (even-odd, exactly
//        as covered_spans() does), so only the pixels inside are visited;
//     d. along each span, compute the depth by coherence (改进四): z from the plane at the
//        span's first pixel, then z += dzdx from pixel to pixel; where it is nearer than the
//        buffer (tie: lower id), store it and the polygon;
//     e. copy the scanline's buffers into the frame.
// Exactness: the stepped depth is within depth_error_bound() of the plane's value, so it decides
// every comparison whose two depths are further apart than the bounds; the rare closer ones
// (polygons meeting at the pixel) are decided by ray_depth_wins(), in double at the pixel
// centre, tie to the lower id, as the reference decides them. Re-anchoring at each span start
// (rather than also stepping from line to line) is what keeps that bound at a few roundings.
// Trace: one step per scanline with its active edges and active polygons.
#include <cstdint>
#include <limits>

#include "common/cancel.h"
#include "pipeline/ray_depth.h"
#include "visibility/registry.h"
#include "visibility/scanline_tables.h"

namespace cgw {
namespace {

constexpr std::uint32_t kNoPolygon = std::numeric_limits<std::uint32_t>::max();

struct Counts {
  std::uint64_t fragments = 0, depth_writes = 0, spans = 0, depth_evaluations = 0;
  std::uint64_t near_ties = 0, active_edges_sum = 0, rows_with_edges = 0;
  std::size_t active_edges_max = 0, active_polygons_max = 0;
};

class ScanlineZBuffer final : public VisibilityAlgorithm {
 public:
  VisibilityFrame run(const ScreenScene& scene, Trace* trace) const override {
    const int width = scene.width();
    VisibilityFrame frame(width, scene.height());
    ScanlineTables tables(scene);  // step 1
    std::vector<double> bounds;
    for (const ScreenPolygon& p : scene.polygons) {
      bounds.push_back(depth_error_bound(p.depth, width, scene.height()));
    }
    std::vector<double> line_z(static_cast<std::size_t>(width));
    std::vector<std::uint32_t> line_polygon(static_cast<std::size_t>(width));
    std::vector<PixelSpan> spans;
    Counts n;
    for (int j = 0; j < scene.height(); ++j) {
      throw_if_cancelled();
      std::fill(line_z.begin(), line_z.end(), std::numeric_limits<double>::infinity());  // 2a
      std::fill(line_polygon.begin(), line_polygon.end(), kNoPolygon);
      tables.advance_to(j);  // 2b
      if (tracing(trace)) [[unlikely]] {
        record_scanline_step(scene, tables, j, *trace);
      }
      tables.active_edges.sort_by_polygon_then_crossing();
      const std::span<const ActiveEdge> aet = tables.active_edges.entries();
      n.active_polygons_max =
          std::max(n.active_polygons_max, tables.active_polygons.entries().size());
      if (aet.empty()) continue;
      n.active_edges_max = std::max(n.active_edges_max, aet.size());
      n.active_edges_sum += aet.size();
      ++n.rows_with_edges;
      for (std::size_t first = 0; first < aet.size();) {
        std::size_t last = first;
        while (last < aet.size() && aet[last].polygon == aet[first].polygon) ++last;
        const std::uint32_t p = aet[first].polygon;
        spans.clear();
        pair_crossings(aet.subspan(first, last - first), width, spans);  // 2c
        for (const PixelSpan& span : spans) {
          draw_span(scene, bounds, p, span, j, line_z, line_polygon, frame, n);  // 2d
        }
        first = last;
      }
      for (int i = 0; i < width; ++i) {  // 2e
        const std::uint32_t p = line_polygon[static_cast<std::size_t>(i)];
        if (p == kNoPolygon) continue;
        frame.ids[frame.index(i, j)] = scene.polygons[p].id;
        frame.depth[frame.index(i, j)] = static_cast<float>(line_z[static_cast<std::size_t>(i)]);
      }
    }
    const std::size_t memory = tables.memory_bytes() + line_z.capacity() * sizeof(double) +
                               line_polygon.capacity() * sizeof(std::uint32_t) +
                               bounds.capacity() * sizeof(double) +
                               spans.capacity() * sizeof(PixelSpan);
    publish(n, memory, frame.counters);
    return frame;
  }

 private:
  static void draw_span(const ScreenScene& scene, const std::vector<double>& bounds,
                        std::uint32_t p, const PixelSpan& span, int j, std::vector<double>& line_z,
                        std::vector<std::uint32_t>& line_polygon, VisibilityFrame& frame,
                        Counts& n) {
    const ScreenPolygon& poly = scene.polygons[p];
    ++n.spans;
    ++n.depth_evaluations;
    SpanDepth depth(poly.depth, span.begin, j);
    for (int i = span.begin; i < span.end; ++i, depth.step()) {
      const std::size_t at = static_cast<std::size_t>(i);
      ++n.fragments;
      ++frame.depth_complexity[frame.index(i, j)];
      const std::uint32_t q = line_polygon[at];
      bool wins = q == kNoPolygon;
      if (!wins && depths_may_tie(depth.z(), line_z[at], bounds[p] + bounds[q])) {
        ++n.near_ties;
        n.depth_evaluations += 2;
        wins = ray_depth_wins(poly, scene.polygons[q], sample_ray(scene.view, i, j));
      } else if (!wins) {
        wins = depth.z() < line_z[at];
      }
      if (wins) {
        line_z[at] = depth.z();
        line_polygon[at] = p;
        ++n.depth_writes;
      }
    }
  }

  static void publish(const Counts& n, std::size_t memory, CounterSet& c) {
    const double rows = static_cast<double>(n.rows_with_edges);
    c.set("visibility/fragments", static_cast<double>(n.fragments));
    c.set("visibility/depth_writes", static_cast<double>(n.depth_writes));
    c.set("visibility/spans", static_cast<double>(n.spans));
    c.set("visibility/depth_evaluations", static_cast<double>(n.depth_evaluations));
    c.set("visibility/near_ties", static_cast<double>(n.near_ties));
    c.set("visibility/active_edges_max", static_cast<double>(n.active_edges_max));
    c.set("visibility/active_edges_mean",
          rows > 0 ? static_cast<double>(n.active_edges_sum) / rows : 0.0);
    c.set("visibility/active_polygons_max", static_cast<double>(n.active_polygons_max));
    c.set("visibility/memory_bytes", static_cast<double>(memory));
  }
};

}  // namespace

VisibilityAlgorithmInfo scanline_zbuffer_info() {
  return {.name = "scanline-zbuffer",
          .summary =
              "scanline z-buffer: polygon/edge classification tables, active polygon/edge tables, "
              "one-scanline depth buffer, depth by increments",
          .create = [](const OptionValues&) { return std::make_unique<ScanlineZBuffer>(); }};
}

}  // namespace cgw
