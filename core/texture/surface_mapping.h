// Per-pixel texture coordinates and their screen derivatives, exact and perspective-correct by
// construction (ARCHITECTURE: "computed exactly from the polygon's plane and the pixel position"):
//   1. uv is an affine function of the point on the polygon's plane, fitted once per polygon to
//      its vertices' uvs (exact for triangles and for any polygon whose uvs are affine),
//   2. the eye ray through window point (x, y) meets the eye-space plane n.P = offset at
//      P = o + s d, s = (offset - n.o) / (n.d); o and d are affine in x and y,
//   3. so uv = (U, V) / W with U, V, W affine in the window point (ProjectiveUv below, fitted
//      once per polygon), and the derivatives are closed-form too: du/dx = (U_x - u W_x) / W,
//      likewise for v and y; no finite differences, so they do not depend on neighbouring pixels
//      or on the polygon's edges. A pixel costs one division and a dozen products.
#pragma once

#include <cmath>
#include <glm/glm.hpp>
#include <optional>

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
  const ProjectiveUv& projective_uv() const { return projective_; }
  // at(i0 + k + 1/2, y) for k < n (at most out's capacity) into out, for one run of a row;
  // returns how many from the first have a footprint (out's entries past them are unspecified).
  // The same numbers as at(), vectorised.
  std::size_t row_footprints(int i0, double y, std::size_t n, FootprintBuffer& out) const noexcept;

  // W below this: the ray runs along the plane (for a perspective camera W = n.d, the cosine
  // between the plane's normal and the ray, times the ray's length).
  static constexpr double kParallelEpsilon = 1e-15;

 private:
  ProjectiveUv projective_;  // what at(), uv_at() and row_footprints() evaluate
};

namespace surface_detail {
inline double affine(const glm::dvec3& c, double x, double y) { return c.x * x + c.y * y + c.z; }
inline bool meets_plane(const ProjectiveUv& p, double x, double y) {
  return affine(p.front, x, y) > 0 && affine(p.w, x, y) >= SurfaceMapping::kParallelEpsilon;
}
// The footprint wherever meets_plane() holds (garbage, never a trap, elsewhere).
inline Footprint projective_footprint(const ProjectiveUv& p, double x, double y) {
  const double r = 1.0 / affine(p.w, x, y);
  const double u = affine(p.u, x, y) * r, v = affine(p.v, x, y) * r;
  return Footprint{{u, v},
                   {(p.u.x - u * p.w.x) * r, (p.v.x - v * p.w.x) * r},
                   {(p.u.y - u * p.w.y) * r, (p.v.y - v * p.w.y) * r}};
}
}  // namespace surface_detail

inline std::optional<glm::dvec2> SurfaceMapping::uv_at(double x, double y) const {
  if (!surface_detail::meets_plane(projective_, x, y)) return std::nullopt;
  const double r = 1.0 / surface_detail::affine(projective_.w, x, y);
  return glm::dvec2(surface_detail::affine(projective_.u, x, y) * r,
                    surface_detail::affine(projective_.v, x, y) * r);
}

inline std::optional<Footprint> SurfaceMapping::at(double x, double y) const {
  if (!surface_detail::meets_plane(projective_, x, y)) return std::nullopt;
  return surface_detail::projective_footprint(projective_, x, y);
}

}  // namespace cgw
