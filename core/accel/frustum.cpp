#include "accel/frustum.h"

#include <cmath>

namespace cgw {

std::string_view to_string(FrustumSide side) {
  switch (side) {
    case FrustumSide::outside:
      return "outside";
    case FrustumSide::intersecting:
      return "intersecting";
    case FrustumSide::inside:
      return "inside";
  }
  return "?";
}

glm::dvec3 positive_vertex(const Aabb& box, const glm::dvec3& normal) {
  return {normal.x >= 0 ? box.hi.x : box.lo.x, normal.y >= 0 ? box.hi.y : box.lo.y,
          normal.z >= 0 ? box.hi.z : box.lo.z};
}

glm::dvec3 negative_vertex(const Aabb& box, const glm::dvec3& normal) {
  return {normal.x >= 0 ? box.lo.x : box.hi.x, normal.y >= 0 ? box.lo.y : box.hi.y,
          normal.z >= 0 ? box.lo.z : box.hi.z};
}

Frustum::Frustum(const ViewTransform& vt) : eye_(vt.camera.eye) {
  // Clip space keeps -w <= x, y, z <= w; with clip = P * (e, 1) each inequality is a plane in
  // eye space, (row3 +- row_k) . (e, 1) >= 0 (Gribb and Hartmann). Eye space is the world moved
  // by -eye and turned by R, so the plane's world normal is R^T times its eye normal.
  const glm::dmat4& p = vt.projection;
  const glm::dmat3 rotation(vt.view);
  auto row = [&](int r) { return glm::dvec4(p[0][r], p[1][r], p[2][r], p[3][r]); };
  const std::array<glm::dvec4, 6> eye_planes = {row(3) + row(0), row(3) - row(0), row(3) + row(1),
                                                row(3) - row(1), row(3) + row(2), row(3) - row(2)};
  for (std::size_t k = 0; k < planes_.size(); ++k) {
    const glm::dvec4& q = eye_planes[k];
    const glm::dvec3 eye_normal(q);
    const double length = glm::length(eye_normal);
    planes_[k].normal = glm::transpose(rotation) * (eye_normal / length);
    planes_[k].offset = q.w / length;
  }
}

FrustumSide Frustum::classify(const Aabb& world_box, FrustumTestCounts* counts) const {
  const Aabb box{world_box.lo - eye_, world_box.hi - eye_};
  // Rounding in the plane coefficients and the box is relative to the sizes involved.
  const glm::dvec3 m = glm::max(glm::abs(box.lo), glm::abs(box.hi));
  const double margin = 1e-9 * (1.0 + std::max({m.x, m.y, m.z}));
  FrustumSide side = FrustumSide::inside;
  std::uint64_t tests = 0;
  for (const FrustumPlane& plane : planes_) {
    ++tests;
    if (plane.distance(positive_vertex(box, plane.normal)) < -margin) {
      side = FrustumSide::outside;
      break;
    }
    ++tests;
    if (plane.distance(negative_vertex(box, plane.normal)) < margin) {
      side = FrustumSide::intersecting;
    }
  }
  if (counts != nullptr) {
    ++counts->boxes;
    counts->plane_tests += tests;
    if (side == FrustumSide::outside) ++counts->outside;
    if (side == FrustumSide::intersecting) ++counts->intersecting;
    if (side == FrustumSide::inside) ++counts->inside;
  }
  return side;
}

}  // namespace cgw
