// The measurements the loader judges a polygon by: its best-fit plane, its size, its area and
// how far it strays from flat.
#pragma once

#include <glm/glm.hpp>
#include <span>

namespace cgw::scene_io {

// Below this fraction of extent², a polygon's area counts as zero: its vertices are collinear
// or repeated, and it would cover no pixel while breaking plane equations downstream.
inline constexpr double kZeroAreaRelative = 1e-12;

struct PolygonShape {
  glm::dvec3 centroid{0.0};         // mean of the vertices
  glm::dvec3 normal{0.0};           // unit normal of the best-fit plane (zero when area is zero)
  double area = 0.0;                // of the projection onto that plane
  double extent = 0.0;              // diagonal of the bounding box: the polygon's largest size
  double max_plane_distance = 0.0;  // largest distance of a vertex from the best-fit plane
};

// Newell's method: the normal's components are the areas of the polygon's projections onto the
// coordinate planes; exact for planar polygons and a robust average plane for nearly planar ones,
// whatever their vertex order or concavity (Sutherland, Sproull, Schumacker 1974; Tampieri,
// "Newell's Method for Computing the Plane Equation of a Polygon", Graphics Gems III). The plane
// passes through the centroid, and the sums are taken relative to it so that polygons far from the
// origin keep their precision.
PolygonShape measure_polygon(std::span<const glm::dvec3> vertices);

bool has_zero_area(const PolygonShape& shape);

}  // namespace cgw::scene_io
