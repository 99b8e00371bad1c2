#include "pipeline/clip.h"

#include <array>

namespace cgw {
namespace {

// Signed distances to the six planes; >= 0 is inside.
double plane_distance(const glm::dvec4& v, int plane) {
  switch (plane) {
    case 0:
      return v.w + v.x;
    case 1:
      return v.w - v.x;
    case 2:
      return v.w + v.y;
    case 3:
      return v.w - v.y;
    case 4:
      return v.w + v.z;  // near
    default:
      return v.w - v.z;  // far
  }
}

bool lexicographically_less(const glm::dvec4& a, const glm::dvec4& b) {
  for (int k = 0; k < 4; ++k) {
    if (a[k] != b[k]) return a[k] < b[k];
  }
  return false;
}

// Where edge (a, b) crosses the plane. The endpoints are put in a canonical order first so that
// two polygons sharing the edge, which walk it in opposite directions, get the same bits.
glm::dvec4 intersect(glm::dvec4 a, glm::dvec4 b, int plane) {
  if (lexicographically_less(b, a)) std::swap(a, b);
  const double da = plane_distance(a, plane);
  const double db = plane_distance(b, plane);
  const double t = da / (da - db);
  return a + t * (b - a);
}

}  // namespace

ClipOutcome clip_polygon(std::vector<glm::dvec4>& polygon) {
  constexpr int kPlanes = 6;
  bool cut = false;
  std::vector<glm::dvec4> out;
  for (int plane = 0; plane < kPlanes && !polygon.empty(); ++plane) {
    out.clear();
    const std::size_t n = polygon.size();
    for (std::size_t k = 0; k < n; ++k) {
      const glm::dvec4& cur = polygon[k];
      const glm::dvec4& next = polygon[(k + 1) % n];
      const double dc = plane_distance(cur, plane);
      const double dn = plane_distance(next, plane);
      if (dc >= 0.0) out.push_back(cur);
      if ((dc >= 0.0) != (dn >= 0.0)) {
        out.push_back(intersect(cur, next, plane));
        cut = true;
      }
    }
    polygon.swap(out);
  }
  if (polygon.size() < 3) {
    polygon.clear();
    return ClipOutcome::outside;
  }
  return cut ? ClipOutcome::clipped : ClipOutcome::inside;
}

}  // namespace cgw
