// From-point visibility: a potentially visible set computed every frame for the current
// viewpoint, without precomputation, for large scenes. The window-space kd-tree of the ray
// caster is walked front to back (nearer depth slabs first); each node, and then each polygon,
// is first tested against an occlusion buffer of what has been drawn so far: if at every pixel
// centre its box covers, something already drawn is strictly nearer than the box's nearest
// depth, nothing in it can be seen and it is skipped. Polygons that pass are drawn into the
// buffer (their exact depth at the covered pixel centres) and join the set.
//
// It is conservative at the sample points the picture is made of: a polygon seen at any pixel
// centre is in the set (tests/pvs_test.cpp checks it against ray casting).
#pragma once

#include <cstdint>
#include <vector>

#include "pipeline/screen_scene.h"

namespace cgw {

struct PointPvs {
  std::vector<PolygonId> polygons;  // sorted
  double build_ms = 0.0;            // tree build included
  std::uint64_t nodes_visited = 0;
  std::uint64_t nodes_occluded = 0;
  std::uint64_t polygons_occluded = 0;  // tested on their own and found hidden
  std::uint64_t occlusion_samples = 0;  // buffer reads made by the occlusion tests
  std::uint64_t samples_drawn = 0;      // buffer writes attempted by drawn polygons
};

PointPvs compute_point_pvs(const ScreenScene& scene);

}  // namespace cgw
