// Ear-clipping triangulation of a planar simple polygon (convex or concave), for consumers that
// only draw triangles (the OpenGL peer). Visibility algorithms never need it: they rasterise
// polygons directly with the shared fill rule.
#pragma once

#include <array>
#include <cstddef>
#include <glm/glm.hpp>
#include <vector>

namespace cgw {

using Triangle = std::array<std::size_t, 3>;  // indices into the polygon's vertices

// n - 2 triangles with the polygon's winding, covering it exactly once. For a self-intersecting
// polygon (no ear left) the rest is fanned from its first remaining vertex.
std::vector<Triangle> triangulate_polygon(const std::vector<glm::dvec3>& vertices);

}  // namespace cgw
