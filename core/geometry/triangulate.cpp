#include "geometry/triangulate.h"

#include <cmath>

namespace cgw {
namespace {

double cross2(const glm::dvec2& o, const glm::dvec2& a, const glm::dvec2& b) {
  return (a.x - o.x) * (b.y - o.y) - (a.y - o.y) * (b.x - o.x);
}

// Projects onto the coordinate plane most parallel to the polygon (drop the normal's largest
// axis), keeping the winding counter-clockwise when the normal points at the viewer.
std::vector<glm::dvec2> project_to_2d(const std::vector<glm::dvec3>& v) {
  glm::dvec3 n{0.0};
  for (std::size_t k = 0; k < v.size(); ++k) {
    const glm::dvec3 a = v[k] - v[0];
    const glm::dvec3 b = v[(k + 1) % v.size()] - v[0];
    n += glm::cross(a, b);
  }
  const glm::dvec3 m = glm::abs(n);
  const int drop = m.x >= m.y && m.x >= m.z ? 0 : (m.y >= m.z ? 1 : 2);
  const int u = (drop + 1) % 3, w = (drop + 2) % 3;
  const double flip = n[drop] < 0.0 ? -1.0 : 1.0;
  std::vector<glm::dvec2> out;
  out.reserve(v.size());
  for (const glm::dvec3& p : v) out.push_back({p[u], flip * p[w]});
  return out;
}

bool inside_triangle(const glm::dvec2& p, const glm::dvec2& a, const glm::dvec2& b,
                     const glm::dvec2& c) {
  return cross2(a, b, p) >= 0.0 && cross2(b, c, p) >= 0.0 && cross2(c, a, p) >= 0.0;
}

}  // namespace

std::vector<Triangle> triangulate_polygon(const std::vector<glm::dvec3>& vertices) {
  std::vector<Triangle> out;
  if (vertices.size() < 3) return out;
  const std::vector<glm::dvec2> p = project_to_2d(vertices);
  std::vector<std::size_t> ring(vertices.size());
  for (std::size_t k = 0; k < ring.size(); ++k) ring[k] = k;
  while (ring.size() > 3) {
    bool clipped = false;
    for (std::size_t k = 0; k < ring.size() && !clipped; ++k) {
      const std::size_t ia = ring[(k + ring.size() - 1) % ring.size()];
      const std::size_t ib = ring[k];
      const std::size_t ic = ring[(k + 1) % ring.size()];
      if (cross2(p[ia], p[ib], p[ic]) <= 0.0) continue;  // reflex or degenerate corner
      bool ear = true;
      for (std::size_t other : ring) {
        if (other == ia || other == ib || other == ic) continue;
        if (inside_triangle(p[other], p[ia], p[ib], p[ic])) {
          ear = false;
          break;
        }
      }
      if (!ear) continue;
      out.push_back({ia, ib, ic});
      ring.erase(ring.begin() + static_cast<std::ptrdiff_t>(k));
      clipped = true;
    }
    if (!clipped) break;  // not simple: fan the rest below
  }
  for (std::size_t k = 1; k + 1 < ring.size(); ++k) out.push_back({ring[0], ring[k], ring[k + 1]});
  return out;
}

}  // namespace cgw
