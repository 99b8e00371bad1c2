#include "scene/vertex_normals.h"

#include <cmath>
#include <map>
#include <numbers>
#include <tuple>

namespace cgw {

glm::dvec3 newell_normal(const std::vector<glm::dvec3>& v) {
  glm::dvec3 n(0.0);
  for (std::size_t i = 0; i < v.size(); ++i) {
    const glm::dvec3& a = v[i];
    const glm::dvec3& b = v[(i + 1) % v.size()];
    n +=
        glm::dvec3((a.y - b.y) * (a.z + b.z), (a.z - b.z) * (a.x + b.x), (a.x - b.x) * (a.y + b.y));
  }
  return n;
}

void compute_vertex_normals(std::vector<Polygon>& polygons, double crease_deg) {
  using Key = std::tuple<double, double, double>;
  std::vector<glm::dvec3> face(polygons.size());
  std::map<Key, std::vector<std::size_t>> faces_at;  // exact position -> faces with a corner there
  for (std::size_t f = 0; f < polygons.size(); ++f) {
    face[f] = newell_normal(polygons[f].vertices);
    for (const glm::dvec3& p : polygons[f].vertices) {
      std::vector<std::size_t>& list = faces_at[Key(p.x, p.y, p.z)];
      if (list.empty() || list.back() != f) list.push_back(f);
    }
  }
  const double cos_crease = std::cos(crease_deg * std::numbers::pi / 180.0);
  for (std::size_t f = 0; f < polygons.size(); ++f) {
    Polygon& polygon = polygons[f];
    const glm::dvec3 own = glm::length(face[f]) > 0 ? glm::normalize(face[f]) : glm::dvec3(0.0);
    polygon.normals.assign(polygon.vertices.size(), own);
    for (std::size_t i = 0; i < polygon.vertices.size(); ++i) {
      const glm::dvec3& p = polygon.vertices[i];
      glm::dvec3 sum(0.0);
      for (std::size_t g : faces_at[Key(p.x, p.y, p.z)]) {
        const double length = glm::length(face[g]);
        if (length == 0) continue;
        // Within the crease: the angle between the two faces' normals is at most crease_deg.
        if (g == f || glm::dot(own, face[g] / length) >= cos_crease) sum += face[g];
      }
      if (glm::length(sum) > 0) polygon.normals[i] = glm::normalize(sum);
    }
  }
}

}  // namespace cgw
