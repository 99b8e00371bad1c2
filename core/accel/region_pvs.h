// From-region visibility: for each cell (room) of a scene divided into cells and portals
// (doorways), the set of cells, and so of polygons, that may be seen from ANYWHERE in it,
// computed ahead of time; at run time the camera's cell indexes its set.
//
// A cell D is visible from cell S when some line passes from S through a sequence of portals
// S -> C1 -> ... -> D. Walls are vertical, so this is decided in the floor plan (x, z): a 3D
// line through the openings projects to a 2D line through the portals' floor-plan segments,
// which makes the 2D test conservative (it may keep a cell that lintels hide, never drop one
// that is seen). A 2D line stabs a sequence of segments, each crossed the same way, when it has
// every segment's left end on its left and right end on its right: two point sets separable by
// a line, and then a separating line passes through two of the points (Teller's observation),
// so trying the lines through pairs of endpoints decides it exactly.
#pragma once

#include <cstdint>
#include <optional>

#include "scene/scene.h"

namespace cgw {

struct RegionPvsStats {
  double build_ms = 0.0;
  std::uint64_t portal_sequences = 0;  // sequences tested for a stabbing line
  std::uint64_t stabbing_lines_tried = 0;
  std::uint64_t depth_limit_hits = 0;  // sequences cut at max_portals (then all beyond is kept)
  std::uint64_t polygons_outside_cells = 0;  // in every set, as they belong to no cell
};

struct RegionPvsOptions {
  int max_portals =
      32;  // longest portal sequence followed; beyond it, everything reachable is kept
};

// Fills Cell::pvs_cells and Cell::pvs_polygons of every cell. A polygon belongs to each cell
// whose closed box its box overlaps (a wall to both rooms); one overlapping no cell is in every
// set. A scene without cells is left as it is.
RegionPvsStats precompute_region_pvs(Scene& scene, const RegionPvsOptions& options = {});

// The cell whose closed box holds `point` (the first, if it lies on a shared wall).
std::optional<std::size_t> cell_containing(const Scene& scene, const glm::dvec3& point);

}  // namespace cgw
