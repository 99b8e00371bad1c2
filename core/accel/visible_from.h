// What is truly seen, by ray casting, to check a potentially visible set against: from one
// viewpoint in every direction (six 90-degree cube faces), or from many viewpoints spread over
// a cell. A PVS must contain everything these find.
#pragma once

#include <set>

#include "scene/scene.h"

namespace cgw {

struct SightSampling {
  int face_resolution = 64;    // pixels per side of each cube face
  int positions_per_axis = 3;  // viewpoints on a grid inside the cell, per axis
};

std::set<PolygonId> visible_from_point(const Scene& scene, const glm::dvec3& eye,
                                       int face_resolution);
// Viewpoints: a grid inside the cell, plus, for each of its portals, points just inside the
// doorway at its middle and near both jambs (where one sees furthest through it).
std::set<PolygonId> visible_from_cell(const Scene& scene, std::size_t cell,
                                      const SightSampling& sampling = {});

}  // namespace cgw
