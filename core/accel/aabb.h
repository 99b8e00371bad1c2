// Axis-aligned bounding boxes: the cheap test in front of every exact one. A ray or a box that
// misses a primitive's box cannot meet the primitive, so the exact test is skipped; a box test
// never changes an answer, only how much work it takes (counted as box tests against exact
// tests avoided).
#pragma once

#include <algorithm>
#include <cmath>
#include <glm/glm.hpp>
#include <limits>

namespace cgw {

struct Aabb {
  glm::dvec3 lo{std::numeric_limits<double>::infinity()};
  glm::dvec3 hi{-std::numeric_limits<double>::infinity()};

  bool empty() const { return lo.x > hi.x || lo.y > hi.y || lo.z > hi.z; }
  void extend(const glm::dvec3& p) {
    lo = glm::min(lo, p);
    hi = glm::max(hi, p);
  }
  void extend(const Aabb& b) {
    lo = glm::min(lo, b.lo);
    hi = glm::max(hi, b.hi);
  }
  glm::dvec3 extent() const { return hi - lo; }
  glm::dvec3 centre() const { return 0.5 * (lo + hi); }
  double surface_area() const {
    if (empty()) return 0.0;
    const glm::dvec3 e = extent();
    return 2.0 * (e.x * e.y + e.y * e.z + e.z * e.x);
  }
  int longest_axis() const {
    const glm::dvec3 e = extent();
    return e.x >= e.y && e.x >= e.z ? 0 : (e.y >= e.z ? 1 : 2);
  }
  // Closed boxes: touching counts as overlapping.
  bool overlaps(const Aabb& b) const {
    return lo.x <= b.hi.x && b.lo.x <= hi.x && lo.y <= b.hi.y && b.lo.y <= hi.y && lo.z <= b.hi.z &&
           b.lo.z <= hi.z;
  }
  bool contains(const glm::dvec3& p) const {
    return lo.x <= p.x && p.x <= hi.x && lo.y <= p.y && p.y <= hi.y && lo.z <= p.z && p.z <= hi.z;
  }
  // Grown by `relative` of its largest extent or coordinate magnitude, so that a point computed
  // in floating point on a primitive's surface is never just outside the primitive's box.
  Aabb padded(double relative) const {
    const glm::dvec3 m = glm::max(glm::abs(lo), glm::abs(hi));
    const double scale = std::max({m.x, m.y, m.z, extent().x, extent().y, extent().z});
    const glm::dvec3 pad(relative * scale);
    return {lo - pad, hi + pad};
  }
};

template <typename Points>
Aabb bounds_of(const Points& points) {
  Aabb box;
  for (const auto& p : points) box.extend(glm::dvec3(p));
  return box;
}

// The part [t0, t1] of the ray origin + t * direction, t in [t_min, t_max], inside the box;
// false when there is none. A zero direction component is handled without 0 * inf: the ray is
// then inside the slab for all t or for none. The interval is widened by a few ulps so a ray
// grazing a face is never lost to rounding.
inline bool ray_box(const Aabb& box, const glm::dvec3& origin, const glm::dvec3& inv_direction,
                    const glm::dvec3& direction, double t_min, double t_max, double& t0,
                    double& t1) {
  t0 = t_min;
  t1 = t_max;
  for (int a = 0; a < 3; ++a) {
    if (direction[a] == 0.0) {
      if (origin[a] < box.lo[a] || origin[a] > box.hi[a]) return false;
      continue;
    }
    double near = (box.lo[a] - origin[a]) * inv_direction[a];
    double far = (box.hi[a] - origin[a]) * inv_direction[a];
    if (near > far) std::swap(near, far);
    constexpr double kWiden = 4.0 * std::numeric_limits<double>::epsilon();
    near -= std::abs(near) * kWiden;
    far += std::abs(far) * kWiden;
    t0 = std::max(t0, near);
    t1 = std::min(t1, far);
    if (t0 > t1) return false;
  }
  return true;
}

}  // namespace cgw
