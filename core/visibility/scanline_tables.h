// The tables of the two scanline algorithms of the course notes (ch. 7: 扫描线Z-Buffer算法,
// 扫描线消隐算法):
//
//   多边形分类表  PolygonClassificationTable  polygons bucketed by the first scanline they cover
//   边分类表      EdgeClassificationTable     edges bucketed by their top scanline, each with its
//                                             exact crossing on that scanline and its increment
//   活化多边形表  ActivePolygonTable          the polygons the current scanline crosses
//   活化边表      ActiveEdgeTable             the edges the current scanline crosses, with their
//                                             crossings stepped from one scanline to the next
//
// Both `scanline-zbuffer` and `scanline` walk the rows top to bottom with ScanlineTables; the
// tables follow the shared sampling rule (raster/sampling.h) exactly: an edge is active on the
// sample rows it spans (half-open, horizontal edges never), and its crossing is the integer
// RasterEdge::first_pixel_right_of(), kept exact while stepping by a DDA on the fixed-point grid.
#pragma once

#include <cmath>
#include <cstddef>
#include <cstdint>
#include <span>
#include <vector>

#include "pipeline/screen_scene.h"
#include "raster/edge_stepper.h"
#include "raster/sampling.h"
#include "visibility/trace.h"

namespace cgw {

// One entry of the edge classification table (边分类表).
struct EdgeRecord {
  std::uint32_t polygon = 0;  // index into ScreenScene::polygons
  std::uint32_t edge = 0;     // index into that polygon's RasterEdges
  RowRange rows;              // clipped to the image, never empty
  EdgeCrossing crossing;      // on rows.begin
};

// One entry of the polygon classification table (多边形分类表) and of the active polygon table.
struct PolygonRecord {
  std::uint32_t polygon = 0;  // index into ScreenScene::polygons
  PolygonId id = kBackgroundId;
  RowRange rows;  // the rows where at least one of its edges is active
};

// One entry of the active edge table (活化边表).
struct ActiveEdge {
  std::uint32_t polygon = 0;
  std::uint32_t edge = 0;
  int row_end = 0;        // leaves the table on this row
  EdgeCrossing crossing;  // on the current row
};

// Records bucketed by the scanline they start on, stored flat: bucket j is
// records[offsets[j] .. offsets[j + 1]).
template <typename Record>
class ScanlineBuckets {
 public:
  ScanlineBuckets() = default;
  ScanlineBuckets(std::vector<Record> records, int height);
  std::span<const Record> starting_at(int j) const {
    return {records_.data() + offsets_[j], records_.data() + offsets_[j + 1]};
  }
  std::size_t size() const { return records_.size(); }
  std::span<const Record> all() const { return records_; }
  std::size_t memory_bytes() const {
    return records_.capacity() * sizeof(Record) + offsets_.capacity() * sizeof(std::size_t);
  }

 private:
  std::vector<Record> records_;
  std::vector<std::size_t> offsets_;
};

class EdgeClassificationTable {
 public:
  explicit EdgeClassificationTable(const ScreenScene& scene);
  std::span<const EdgeRecord> starting_at(int j) const { return buckets_.starting_at(j); }
  std::span<const EdgeRecord> all() const { return buckets_.all(); }
  std::size_t memory_bytes() const { return buckets_.memory_bytes(); }

 private:
  ScanlineBuckets<EdgeRecord> buckets_;
};

class PolygonClassificationTable {
 public:
  PolygonClassificationTable(const ScreenScene& scene, const EdgeClassificationTable& edges);
  std::span<const PolygonRecord> starting_at(int j) const { return buckets_.starting_at(j); }
  std::span<const PolygonRecord> all() const { return buckets_.all(); }
  std::size_t memory_bytes() const { return buckets_.memory_bytes(); }

 private:
  ScanlineBuckets<PolygonRecord> buckets_;
};

class ActivePolygonTable {
 public:
  // Row j: drops the polygons whose last row was j - 1, adds those that start on j.
  void update(int j, const PolygonClassificationTable& table);
  std::span<const PolygonRecord> entries() const { return entries_; }
  std::size_t memory_bytes() const { return entries_.capacity() * sizeof(PolygonRecord); }

 private:
  std::vector<PolygonRecord> entries_;
};

class ActiveEdgeTable {
 public:
  // Row j (rows must come one after another): drops the edges whose last row was j - 1, steps
  // the others' crossings from j - 1 to j, adds the edges that start on j.
  void update(int j, const EdgeClassificationTable& table);
  // Orders for the two algorithms: all crossings left to right (scanline), or each polygon's
  // crossings together, left to right (scanline z-buffer pairs them into spans).
  void sort_by_crossing();
  void sort_by_polygon_then_crossing();
  std::span<const ActiveEdge> entries() const { return entries_; }
  std::size_t memory_bytes() const { return entries_.capacity() * sizeof(ActiveEdge); }

 private:
  std::vector<ActiveEdge> entries_;
  int row_ = -1;
};

// The four tables, advanced together one scanline at a time.
struct ScanlineTables {
  explicit ScanlineTables(const ScreenScene& scene)
      : edge_table(scene), polygon_table(scene, edge_table) {}
  void advance_to(int j) {
    active_polygons.update(j, polygon_table);
    active_edges.update(j, edge_table);
  }
  // Capacities never shrink, so at the end of a run this is the peak.
  std::size_t memory_bytes() const {
    return edge_table.memory_bytes() + polygon_table.memory_bytes() +
           active_polygons.memory_bytes() + active_edges.memory_bytes();
  }

  EdgeClassificationTable edge_table;
  PolygonClassificationTable polygon_table;
  ActivePolygonTable active_polygons;
  ActiveEdgeTable active_edges;
};

// The spans of one polygon on the current row from its active edges (sorted by crossing),
// paired even-odd exactly as covered_spans() pairs them: crossings 1-2, 3-4, ..., clipped to
// [0, width). Appends to `spans`.
void pair_crossings(std::span<const ActiveEdge> polygon_edges, int width,
                    std::vector<PixelSpan>& spans);

// Depth along a span by the notes' increment (改进四: z += dzdx from one pixel to the next),
// anchored from the plane at the span's first pixel. Re-anchoring every span instead of also
// stepping from line to line keeps the error at a few rounding steps of one span (~1e-15 for
// depths ~1) instead of letting it grow with the number of rows.
class SpanDepth {
 public:
  SpanDepth(const DepthPlane& plane, int i, int j)
      : z_(plane.at_pixel_centre(i, j)), dzdx_(plane.dzdx) {}
  double z() const { return z_; }
  void step() { z_ += dzdx_; }

 private:
  double z_;
  double dzdx_;
};

// A bound, for this plane anywhere in a width x height image, on how far a depth from
// SpanDepth (any number of steps up to the width), from DepthPlane::at_pixel_centre(), or from
// the reference's ray distance mapped to window depth can be from the exact depth. Two depths
// further apart than twice the sum of their polygons' bounds compare the same however they
// were computed (depths_may_tie()).
double depth_error_bound(const DepthPlane& plane, int width, int height);

// Two depths, each within its bound of its exact value: could their order differ from that of
// the exact values, of at_pixel_centre()'s values, or of the reference's ray distances (each
// also within its bound)? Only then must the pair be decided by the reference's rule,
// ray_depth_wins() (pipeline/ray_depth.h): two planes meeting at a pixel centre have window
// depths that differ there only by rounding, and DepthPlane's rounding is not the ray's.
inline bool depths_may_tie(double a, double b, double bound_sum) {
  return std::abs(a - b) <= 2.0 * bound_sum;
}

// The trace step both algorithms record once per scanline, after the tables were advanced:
// {"step": "scanline", "y": j, "active_edges": [{"id", "x", "first_pixel"}...],
//  "active_polygons": [ids...]}, each list capped at kTraceListCap entries (the counts are
// "active_edge_count" and "active_polygon_count").
inline constexpr std::size_t kTraceListCap = 64;
void record_scanline_step(const ScreenScene& scene, const ScanlineTables& tables, int j,
                          Trace& trace);

}  // namespace cgw
