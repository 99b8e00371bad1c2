// Scanline hidden-surface removal (扫描线消隐算法): no z-buffer; on each scanline the visibility
// of polygons is decided interval by interval.
//  1. build the polygon classification table and the edge classification table;
//  2. clear the frame to the background (there is no depth buffer to clear); the active edge
//     table starts empty;
//  3. for each scanline, top to bottom:
//     a. update the active polygon table and the active edge table (add what starts on this
//        scanline, drop what ended, step the crossings: exact, integer);
//     b. the active edges' crossings, left to right, cut the scanline into intervals; passing a
//        crossing toggles its polygon in or out (even-odd), so the polygons covering each
//        interval are known without testing any pixel;
//     c. for each interval, compute the covering polygons' depths at its first and last pixel
//        centres; depths are linear along a row, so a polygon nearest at both ends (tie: lower
//        id) is nearest all along: it is P, and the interval shows P;
//     d. otherwise two polygons penetrate inside the interval: split it at the pixel where
//        their depth difference crosses zero and decide each part again by step c.
// Exactness: the answer at every pixel centre is "least DepthPlane::at_pixel_centre() among
// the covering polygons, tie to the lower id", where two depths within rounding of each other
// are ordered as the reference orders them (ray_depth_wins()). A part is filled without
// looking at its inner pixels only when every other polygon is behind P at both ends by more
// than depths_may_tie() allows; otherwise it is split, down to single pixels where depths tie,
// so a rounded crossing position can cost a split but never a wrong pixel.
// Trace: one step per scanline (active edges, active polygons) and one per decided interval or
// part of one: [x0, x1), the covering ids, the visible id, and whether it came from a split.
#include <algorithm>
#include <cassert>
#include <cmath>
#include <cstdint>

#include "common/cancel.h"
#include "pipeline/ray_depth.h"
#include "visibility/registry.h"
#include "visibility/scanline_tables.h"

namespace cgw {
namespace {

struct Part {
  int begin = 0;
  int end = 0;
  bool split = false;  // a part of an interval that was split
};

struct Counts {
  std::uint64_t intervals = 0, depth_comparisons = 0, penetration_splits = 0;
  std::size_t active_edges_max = 0, active_polygons_max = 0;
};

// The working state of one row: the covering set and the scratch the intervals share.
struct RowState {
  std::vector<char> inside;             // per polygon index: odd number of crossings passed
  std::vector<std::uint32_t> covering;  // polygon indices inside the current interval
  std::vector<double> z_first, z_last;  // covering polygons' depths at a part's two ends
  std::vector<Part> parts;              // parts still to decide (a stack)
  std::size_t memory_bytes() const {
    return inside.capacity() * sizeof(char) + covering.capacity() * sizeof(std::uint32_t) +
           (z_first.capacity() + z_last.capacity()) * sizeof(double) +
           parts.capacity() * sizeof(Part);
  }
};

class Scanline final : public VisibilityAlgorithm {
 public:
  VisibilityFrame run(const ScreenScene& scene, Trace* trace) const override {
    VisibilityFrame frame(scene.width(), scene.height());  // step 2
    ScanlineTables tables(scene);                          // step 1
    std::vector<double> bounds;
    for (const ScreenPolygon& p : scene.polygons) {
      bounds.push_back(depth_error_bound(p.depth, scene.width(), scene.height()));
    }
    RowState row;
    row.inside.assign(scene.polygons.size(), 0);
    Counts n;
    for (int j = 0; j < scene.height(); ++j) {
      throw_if_cancelled();
      tables.advance_to(j);  // 3a
      if (tracing(trace)) [[unlikely]] {
        record_scanline_step(scene, tables, j, *trace);
      }
      tables.active_edges.sort_by_crossing();
      const std::span<const ActiveEdge> aet = tables.active_edges.entries();
      n.active_edges_max = std::max(n.active_edges_max, aet.size());
      n.active_polygons_max =
          std::max(n.active_polygons_max, tables.active_polygons.entries().size());
      for (std::size_t k = 0; k < aet.size();) {  // 3b
        const std::int64_t x = aet[k].crossing.first_pixel();
        for (; k < aet.size() && aet[k].crossing.first_pixel() == x; ++k) {
          toggle(row, aet[k].polygon);
        }
        if (k == aet.size() || row.covering.empty()) continue;
        const int begin = static_cast<int>(std::max<std::int64_t>(x, 0));
        const int end =
            static_cast<int>(std::min<std::int64_t>(aet[k].crossing.first_pixel(), scene.width()));
        if (begin >= end) continue;
        ++n.intervals;
        decide_interval(scene, bounds, j, begin, end, row, frame, n, trace);  // 3c, 3d
      }
      assert(row.covering.empty() && "each polygon crosses a row an even number of times");
    }
    CounterSet& c = frame.counters;
    c.set("visibility/intervals", static_cast<double>(n.intervals));
    c.set("visibility/depth_comparisons", static_cast<double>(n.depth_comparisons));
    c.set("visibility/penetration_splits", static_cast<double>(n.penetration_splits));
    c.set("visibility/active_edges_max", static_cast<double>(n.active_edges_max));
    c.set("visibility/active_polygons_max", static_cast<double>(n.active_polygons_max));
    c.set("visibility/memory_bytes",
          static_cast<double>(tables.memory_bytes() + row.memory_bytes() +
                              bounds.capacity() * sizeof(double)));
    return frame;
  }

 private:
  static void toggle(RowState& row, std::uint32_t polygon) {
    row.inside[polygon] = !row.inside[polygon];
    if (row.inside[polygon]) {
      row.covering.push_back(polygon);
    } else {
      std::erase(row.covering, polygon);
    }
  }

  // The covering polygon nearest at pixel i (tie: lower id), with every depth left in `z`.
  // Depths within rounding of each other are ordered as the reference orders them.
  static std::size_t nearest_at(const ScreenScene& scene, const std::vector<double>& bounds,
                                const RowState& row, int i, int j, std::vector<double>& z,
                                Counts& n) {
    z.clear();
    std::size_t best = 0;
    for (std::size_t k = 0; k < row.covering.size(); ++k) {
      const std::uint32_t p = row.covering[k], q = row.covering[best];
      z.push_back(scene.polygons[p].depth.at_pixel_centre(i, j));
      if (k == 0) continue;
      ++n.depth_comparisons;
      const bool nearer =
          depths_may_tie(z[k], z[best], bounds[p] + bounds[q])
              ? ray_depth_wins(scene.polygons[p], scene.polygons[q], sample_ray(scene.view, i, j))
              : z[k] < z[best];
      if (nearer) best = k;
    }
    return best;
  }

  static void decide_interval(const ScreenScene& scene, const std::vector<double>& bounds, int j,
                              int begin, int end, RowState& row, VisibilityFrame& frame, Counts& n,
                              Trace* trace) {
    row.parts.assign(1, Part{begin, end, false});
    while (!row.parts.empty()) {
      const Part part = row.parts.back();
      row.parts.pop_back();
      const std::size_t w = nearest_at(scene, bounds, row, part.begin, j, row.z_first, n);
      const int last = part.end - 1;
      if (row.covering.size() == 1 || last == part.begin) {
        fill(scene, row, row.covering[w], part, j, frame, trace);
        continue;
      }
      nearest_at(scene, bounds, row, last, j, row.z_last, n);
      // The first pixel where another polygon might be nearest than P = covering[w].
      int split_at = part.end;
      for (std::size_t k = 0; k < row.covering.size(); ++k) {
        if (k == w) continue;
        const double bound_sum = bounds[row.covering[k]] + bounds[row.covering[w]];
        const double behind_first = row.z_first[k] - row.z_first[w];
        const double behind_last = row.z_last[k] - row.z_last[w];
        n.depth_comparisons += 2;
        if (depths_may_tie(row.z_first[k], row.z_first[w], bound_sum)) {
          split_at = part.begin + 1;  // a tie at the first pixel: decide it alone
        } else if (behind_last <= 0.0 || depths_may_tie(row.z_last[k], row.z_last[w], bound_sum)) {
          // Linear along the row: the difference reaches zero this many pixels from `begin`.
          const double t = behind_first / (behind_first - behind_last) * (last - part.begin);
          const double crossing = std::ceil(part.begin + std::min<double>(t, last - part.begin));
          split_at = std::min(split_at, static_cast<int>(crossing));
        }
      }
      if (split_at == part.end) {
        fill(scene, row, row.covering[w], part, j, frame, trace);
        continue;
      }
      split_at = std::clamp(split_at, part.begin + 1, last);
      ++n.penetration_splits;
      row.parts.push_back({split_at, part.end, true});  // the left part is decided first
      row.parts.push_back({part.begin, split_at, true});
    }
  }

  static void fill(const ScreenScene& scene, const RowState& row, std::uint32_t visible,
                   const Part& part, int j, VisibilityFrame& frame, Trace* trace) {
    const ScreenPolygon& poly = scene.polygons[visible];
    SpanDepth depth(poly.depth, part.begin, j);
    for (int i = part.begin; i < part.end; ++i, depth.step()) {
      const std::size_t at = frame.index(i, j);
      frame.ids[at] = poly.id;
      frame.depth[at] = static_cast<float>(depth.z());
      frame.depth_complexity[at] = static_cast<std::uint32_t>(row.covering.size());
    }
    if (tracing(trace)) [[unlikely]] {
      nlohmann::ordered_json covering = nlohmann::ordered_json::array();
      for (std::size_t k = 0; k < std::min(row.covering.size(), kTraceListCap); ++k) {
        covering.push_back(scene.polygons[row.covering[k]].id);
      }
      trace->record({{"step", "interval"},
                     {"y", j},
                     {"x0", part.begin},
                     {"x1", part.end},
                     {"covering", std::move(covering)},
                     {"visible", poly.id},
                     {"split", part.split}});
    }
  }
};

}  // namespace

VisibilityAlgorithmInfo scanline_info() {
  return {.name = "scanline",
          .summary =
              "scanline (span) hidden-surface removal: intervals between active edges, depths at "
              "interval ends, split where polygons penetrate; no z-buffer",
          .create = [](const OptionValues&) { return std::make_unique<Scanline>(); }};
}

}  // namespace cgw
