#include "texture/surface_mapping.h"

#include <array>
#include <cmath>

#include "common/vector_clones.h"

namespace cgw {

SurfaceMapping::SurfaceMapping(const ViewTransform& view, const Polygon& polygon, const ScreenPolygon& screen)
    : normal_(screen.eye_normal), offset_(screen.eye_offset) {
  const EyeRay r0 = eye_ray_through(view, 0, 0), rx = eye_ray_through(view, 1, 0), ry = eye_ray_through(view, 0, 1);
  o0_ = r0.origin, ox_ = rx.origin - r0.origin, oy_ = ry.origin - r0.origin;
  d0_ = r0.direction, dx_ = rx.direction - r0.direction, dy_ = ry.direction - r0.direction;

  const std::vector<glm::dvec3>& p = screen.eye_vertices;
  p0_ = p[0];
  const glm::dvec3 n = glm::normalize(normal_);
  const glm::dvec3 helper = std::abs(n.x) < 0.9 ? glm::dvec3(1, 0, 0) : glm::dvec3(0, 1, 0);
  e1_ = glm::normalize(glm::cross(n, helper));
  e2_ = glm::cross(n, e1_);
  // Least squares uv = K (a, b, 1): normal equations (X^T X) K^T = X^T UV.
  glm::dmat3 xtx(0.0);
  glm::dmat3x2 xtuv(0.0);  // columns: for a, b, 1
  for (std::size_t i = 0; i < p.size(); ++i) {
    const glm::dvec3 row(glm::dot(p[i] - p0_, e1_), glm::dot(p[i] - p0_, e2_), 1.0);
    xtx += glm::outerProduct(row, row);
    for (int c = 0; c < 3; ++c) xtuv[c] += row[c] * polygon.uvs[i];
  }
  const glm::dmat3 inv = glm::inverse(xtx);
  // K^T = inv * X^T UV, i.e. K's column c = sum_r inv[r][c] * xtuv[r] (xtx is symmetric).
  for (int c = 0; c < 3; ++c) {
    glm::dvec2 col(0.0);
    for (int r = 0; r < 3; ++r) col += inv[r][c] * xtuv[r];
    k_[c] = col;
  }
  projective_ = fit_projective_uv();
}

// Leaf code, compiled per instruction set (common/vector_clones.h): every textured pixel of a
// frame passes through here. Four pixels at a time in GCC vector types, with the operations of
// surface_detail::projective_footprint in the same order, so the numbers are at()'s to the bit.
CGW_VECTOR_CLONES std::size_t SurfaceMapping::row_footprints(int i0, double y, std::size_t n,
                                                             Footprint* out) const noexcept {
  using Lanes = double __attribute__((vector_size(32)));
  const ProjectiveUv p = projective_;
  // (No helper taking Lanes: passing 32-byte vectors by value has no fixed ABI without AVX.)
  std::size_t k = 0;
  for (; k + 4 <= n; k += 4) {
    const double x0 = i0 + static_cast<double>(k) + 0.5;
    const Lanes x = {x0, x0 + 1.0, x0 + 2.0, x0 + 3.0};
    const Lanes r = 1.0 / ((p.w.x * x + p.w.y * y) + p.w.z);
    const Lanes u = ((p.u.x * x + p.u.y * y) + p.u.z) * r, v = ((p.v.x * x + p.v.y * y) + p.v.z) * r;
    const Lanes ux = (p.u.x - u * p.w.x) * r, vx = (p.v.x - v * p.w.x) * r;
    const Lanes uy = (p.u.y - u * p.w.y) * r, vy = (p.v.y - v * p.w.y) * r;
    for (int m = 0; m < 4; ++m) out[k + std::size_t(m)] = Footprint{{u[m], v[m]}, {ux[m], vx[m]}, {uy[m], vy[m]}};
  }
  for (; k < n; ++k) out[k] = surface_detail::projective_footprint(p, i0 + static_cast<double>(k) + 0.5, y);
  std::size_t valid = 0;
  while (valid < n && surface_detail::meets_plane(p, i0 + static_cast<double>(valid) + 0.5, y)) ++valid;
  return valid;
}

ProjectiveUv SurfaceMapping::fit_projective_uv() const {
  // The ray o + s d meets the plane at s = N / D, N = offset - n.o, D = n.d, and
  // uv = L(o + (N / D) d) = (L(o) D + N L_lin(d)) / D for the affine uv = L(P). With o fixed
  // (perspective) or d fixed (orthographic) numerator and denominator are affine in (x, y), so
  // their values at three window points give the coefficients exactly.
  const bool perspective = ox_ == glm::dvec3(0.0) && oy_ == glm::dvec3(0.0);
  const auto at = [&](double x, double y) {
    const glm::dvec3 o = o0_ + x * ox_ + y * oy_, d = d0_ + x * dx_ + y * dy_;
    const double n = offset_ - glm::dot(normal_, o), den = glm::dot(normal_, d);
    const glm::dvec2 uv = uv_of(o) * den + n * duv_of(d);
    return std::array<double, 4>{uv.x, uv.y, den, n};
  };
  const std::array<double, 4> a = at(0, 0), bx = at(1, 0), by = at(0, 1);
  const auto row = [&](std::size_t k) { return glm::dvec3(bx[k] - a[k], by[k] - a[k], a[k]); };
  ProjectiveUv p{row(0), row(1), row(2), glm::dvec3(0.0)};
  // Hit where s = N / D > 0: perspective N is constant, orthographic D is.
  const double sign = (perspective ? a[3] : a[2]) < 0 ? -1.0 : 1.0;
  p.u *= sign;
  p.v *= sign;
  p.w *= sign;
  p.front = perspective ? p.w : sign * row(3);
  return p;
}

}  // namespace cgw
