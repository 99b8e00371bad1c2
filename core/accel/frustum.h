// The view frustum as six planes, and the course's fast AABB test with two vertices per plane:
// for a plane with inward normal n, the box corner furthest along n (the positive vertex p) and
// the one furthest against it (the negative vertex n) decide everything. If p is outside the
// plane, the whole box is outside the frustum; otherwise if n is outside, the box crosses the
// plane; a box inside all six planes is inside the frustum.
//
// The test is conservative: a box outside the frustum but not wholly outside any single plane
// (a large box off a corner) is reported as intersecting. It then goes on to clipping, which
// removes it exactly, so the picture never depends on the test; only the work does.
#pragma once

#include <array>
#include <cstdint>
#include <string_view>

#include "accel/aabb.h"
#include "pipeline/view_transform.h"

namespace cgw {

enum class FrustumSide { outside, intersecting, inside };
std::string_view to_string(FrustumSide side);

struct FrustumPlane {
  glm::dvec3 normal;  // unit, pointing into the frustum
  double offset = 0;  // inside: dot(normal, p) + offset >= 0
  double distance(const glm::dvec3& p) const { return glm::dot(normal, p) + offset; }
};

struct FrustumTestCounts {
  std::uint64_t boxes = 0;
  std::uint64_t plane_tests = 0;  // p-vertex or n-vertex distances computed
  std::uint64_t outside = 0, intersecting = 0, inside = 0;
};

class Frustum {
 public:
  // The camera's frustum in world space, relative to the eye: boxes are tested after the
  // eye position is subtracted, which keeps far-from-origin scenes exact (as the pipeline does).
  explicit Frustum(const ViewTransform& vt);

  // `box` in world coordinates. The margin makes "outside" and "inside" certain despite
  // rounding: a box within `margin` of a plane counts as crossing it.
  FrustumSide classify(const Aabb& box, FrustumTestCounts* counts = nullptr) const;

  const std::array<FrustumPlane, 6>& planes() const { return planes_; }
  const glm::dvec3& eye() const { return eye_; }

 private:
  std::array<FrustumPlane, 6> planes_;  // left, right, bottom, top, near, far
  glm::dvec3 eye_;
};

// The corners of `box` furthest along and against `normal`.
glm::dvec3 positive_vertex(const Aabb& box, const glm::dvec3& normal);
glm::dvec3 negative_vertex(const Aabb& box, const glm::dvec3& normal);

}  // namespace cgw
