// Per-pixel texture coordinates and their screen derivatives, exact and perspective-correct by
// construction (ARCHITECTURE: "computed exactly from the polygon's plane and the pixel position"):
//   1. uv is an affine function of the point on the polygon's plane, fitted once per polygon to
//      its vertices' uvs (exact for triangles and for any polygon whose uvs are affine),
//   2. the eye ray through window point (x, y) meets the eye-space plane n.P = offset at
//      P = o + s d, s = (offset - n.o) / (n.d); o and d are affine in x and y,
//   3. d(uv)/dx, d(uv)/dy follow from dP/dx = o_x + s_x d + s d_x in closed form,
//      s_x = -((n.o_x)(n.d) + (offset - n.o)(n.d_x)) / (n.d)^2; no finite differences, so the
//      derivatives do not depend on neighbouring pixels or on the polygon's edges.
#pragma once

#include <cmath>
#include <optional>

#include <glm/glm.hpp>

#include "pipeline/screen_scene.h"
#include "scene/scene.h"
#include "texture/footprint.h"

namespace cgw {

// The same mapping in homogeneous form, for closed forms over a pixel's exact footprint: a plane
// seen through a pinhole (or along parallel rays) maps the window projectively, so
//   uv = (U, V) / W,  U, V, W affine in window (x, y): U = u.x x + u.y y + u.z, likewise V, W,
// and the ray meets the plane in front of its origin where front(x, y) > 0 (front = W for a
// perspective camera; orthographic rays all run one way, so W is constant there and front is the
// distance along the ray). W > 0 wherever front > 0.
struct ProjectiveUv {
  glm::dvec3 u{0.0}, v{0.0}, w{0.0}, front{0.0};
};

class SurfaceMapping {
 public:
  // `polygon` must have uvs; `screen` is the same polygon after the view pipeline.
  SurfaceMapping(const ViewTransform& view, const Polygon& polygon, const ScreenPolygon& screen);
  // The footprint at window point (x, y); nullopt where the ray misses the plane (behind the
  // eye, or parallel to it).
  // Inline (below), like the other per-sample steps: every textured pixel calls it.
  std::optional<Footprint> at(double x, double y) const;
  // uv alone, for supersampling.
  std::optional<glm::dvec2> uv_at(double x, double y) const;
  ProjectiveUv projective_uv() const;

 private:
  static constexpr double kParallelEpsilon = 1e-15;  // |n.d| below this: the ray runs along the plane

  glm::dvec2 uv_of(const glm::dvec3& p) const {
    const glm::dvec3 q = p - p0_;
    return k_[0] * glm::dot(q, e1_) + k_[1] * glm::dot(q, e2_) + k_[2];
  }
  glm::dvec2 duv_of(const glm::dvec3& dp) const { return k_[0] * glm::dot(dp, e1_) + k_[1] * glm::dot(dp, e2_); }

  glm::dvec3 normal_{0.0};
  double offset_ = 0.0;
  glm::dvec3 o0_{0.0}, ox_{0.0}, oy_{0.0};  // ray origin at window (0,0) and its x, y steps
  glm::dvec3 d0_{0.0}, dx_{0.0}, dy_{0.0};  // ray direction likewise
  glm::dvec3 p0_{0.0}, e1_{0.0}, e2_{0.0};  // plane basis
  glm::dmat3x2 k_{0.0};                     // uv = k * (a, b, 1), (a, b) plane coordinates
};

inline std::optional<glm::dvec2> SurfaceMapping::uv_at(double x, double y) const {
  const glm::dvec3 o = o0_ + x * ox_ + y * oy_, d = d0_ + x * dx_ + y * dy_;
  const double nd = glm::dot(normal_, d);
  if (std::abs(nd) < kParallelEpsilon) return std::nullopt;
  const double s = (offset_ - glm::dot(normal_, o)) / nd;
  if (!(s > 0)) return std::nullopt;
  return uv_of(o + s * d);
}

inline std::optional<Footprint> SurfaceMapping::at(double x, double y) const {
  const glm::dvec3 o = o0_ + x * ox_ + y * oy_, d = d0_ + x * dx_ + y * dy_;
  const double nd = glm::dot(normal_, d);
  if (std::abs(nd) < kParallelEpsilon) return std::nullopt;
  const double num = offset_ - glm::dot(normal_, o);
  const double s = num / nd;
  if (!(s > 0)) return std::nullopt;
  const auto step = [&](const glm::dvec3& o_step, const glm::dvec3& d_step) {
    const double s_step = (-glm::dot(normal_, o_step) * nd - num * glm::dot(normal_, d_step)) / (nd * nd);
    return duv_of(o_step + s_step * d + s * d_step);
  };
  return Footprint{uv_of(o + s * d), step(ox_, dx_), step(oy_, dy_)};
}

}  // namespace cgw
