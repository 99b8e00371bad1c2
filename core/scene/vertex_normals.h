// Vertex normals of a mesh from its faces, for smooth shading (Gouraud, Phong): at each corner,
// the area-weighted average of the normals of the faces that share the corner's position and
// lie within `crease_deg` of the corner's own face. Smooth within a crease, split across it:
// 180 smooths every shared vertex, 0 gives each face its plane normal.
#pragma once

#include <glm/glm.hpp>
#include <vector>

#include "scene/scene.h"

namespace cgw {

// Newell's method: the polygon's normal scaled by twice its area (zero for no area).
glm::dvec3 newell_normal(const std::vector<glm::dvec3>& vertices);

// Replaces every polygon's `normals`.
void compute_vertex_normals(std::vector<Polygon>& polygons, double crease_deg);

}  // namespace cgw
