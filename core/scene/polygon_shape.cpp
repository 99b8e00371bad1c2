#include "scene/polygon_shape.h"

#include <algorithm>
#include <cmath>

namespace cgw::scene_io {

PolygonShape measure_polygon(std::span<const glm::dvec3> vertices) {
  PolygonShape shape;
  if (vertices.empty()) return shape;

  glm::dvec3 low = vertices[0], high = vertices[0];
  for (const glm::dvec3& v : vertices) {
    shape.centroid += v;
    low = glm::min(low, v);
    high = glm::max(high, v);
  }
  shape.centroid /= static_cast<double>(vertices.size());
  shape.extent = glm::length(high - low);

  glm::dvec3 newell{0.0};
  for (std::size_t i = 0; i < vertices.size(); ++i) {
    const glm::dvec3 a = vertices[i] - shape.centroid;
    const glm::dvec3 b = vertices[(i + 1) % vertices.size()] - shape.centroid;
    newell +=
        glm::dvec3{(a.y - b.y) * (a.z + b.z), (a.z - b.z) * (a.x + b.x), (a.x - b.x) * (a.y + b.y)};
  }
  const double twice_area = glm::length(newell);
  shape.area = twice_area / 2.0;
  if (twice_area > 0.0) {
    shape.normal = newell / twice_area;
    for (const glm::dvec3& v : vertices) {
      shape.max_plane_distance =
          std::max(shape.max_plane_distance, std::abs(glm::dot(v - shape.centroid, shape.normal)));
    }
  }
  return shape;
}

bool has_zero_area(const PolygonShape& shape) {
  return shape.area <= kZeroAreaRelative * shape.extent * shape.extent;
}

}  // namespace cgw::scene_io
