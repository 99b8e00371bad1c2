// Perfect splits for primary rays (KdClipper, accel/kdtree.h). The rays of raycast-kdtree run
// through pixel centres only, so for them the part of a polygon inside a kd-tree cell is the
// set of pixel centres of the cell that the polygon covers (the one sampling rule) at window
// depths inside the cell. A polygon's bounds in a cell are the box of those samples: x and y
// on pixel centres, z the depth plane's range over them (padded for rounding).
//
// Two ways to find them, both never smaller than the samples' box:
//  * exact, row by row: the covered spans of each row of the cell (covered_spans()), cut to
//    the cell's columns and to where the depth plane is inside the cell's depth range;
//  * for a convex polygon over many rows: the polygon clipped to the cell (Sutherland-
//    Hodgman, against its column and row range and its depth slab), the clipped polygon's box
//    shrunk to the pixel centres inside it. Cost by vertices, not rows; a little larger than
//    the exact box along slanted edges.
//
// A cell that a polygon's box overlaps but none of its samples lie in does not get it, and a
// polygon that covers no pixel centre is in no leaf: no ray of the image can meet it there,
// so no answer changes, only the references.
#pragma once

#include <cstdint>
#include <vector>

#include "accel/kdtree.h"
#include "pipeline/screen_scene.h"

namespace cgw {

// Polygons over more rows than this inside a cell are clipped as polygons when convex.
inline constexpr int kExactClipRows = 8;

class SampleClipper final : public KdClipper {
 public:
  explicit SampleClipper(const ScreenScene& scene);

  // The bounds of polygon `prim`'s samples inside `cell`; empty when it has none there.
  Aabb clip(std::uint32_t prim, const Aabb& bounds, const Aabb& cell) const override;
  // The bounds of all of the polygon's samples in the image; empty when it covers none.
  Aabb samples_bounds(std::uint32_t prim) const;
  bool convex(std::uint32_t prim) const;  // convex_on_grid() of the polygon

 private:
  Aabb clip_rows(std::uint32_t prim, int col0, int col1, int row0, int row1, double z0,
                 double z1) const;
  Aabb clip_polygon(std::uint32_t prim, int col0, int col1, int row0, int row1, double z0,
                    double z1) const;

  double depth_pad(std::uint32_t prim) const;  // window-depth rounding, plus a margin

  const ScreenScene& scene_;
};

// Is the polygon, as snapped to the grid, convex? Then the pixel centres it covers are the
// lattice points of a convex set (the covered set under the top-left rule is an intersection
// of half-planes, open or closed), and it covers every pixel centre of a box whose four corner
// centres it covers. Exact: integers on the grid.
bool convex_on_grid(const std::vector<FixedPoint>& vertices);

}  // namespace cgw
