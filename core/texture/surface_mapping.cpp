#include "texture/surface_mapping.h"

#include <array>
#include <cmath>
#include <cstring>

#include "common/vector_clones.h"
#include "texture/texel_lanes.h"

namespace cgw {

namespace {

// The polygon's plane and the eye rays, in the form the mapping is derived in; only the
// projective form it yields (ProjectiveUv) is kept.
struct PlaneFit {
  glm::dvec3 normal{0.0};
  double offset = 0.0;
  glm::dvec3 o0{0.0}, ox{0.0}, oy{0.0};  // ray origin at window (0,0) and its x, y steps
  glm::dvec3 d0{0.0}, dx{0.0}, dy{0.0};  // ray direction likewise
  glm::dvec3 p0{0.0}, e1{0.0}, e2{0.0};  // plane basis
  glm::dmat3x2 k{0.0};                   // uv = k * (a, b, 1), (a, b) plane coordinates

  PlaneFit(const ViewTransform& view, const Polygon& polygon, const ScreenPolygon& screen)
      : normal(screen.eye_normal), offset(screen.eye_offset) {
    const EyeRay r0 = eye_ray_through(view, 0, 0), rx = eye_ray_through(view, 1, 0),
                 ry = eye_ray_through(view, 0, 1);
    o0 = r0.origin, ox = rx.origin - r0.origin, oy = ry.origin - r0.origin;
    d0 = r0.direction, dx = rx.direction - r0.direction, dy = ry.direction - r0.direction;

    const std::vector<glm::dvec3>& p = screen.eye_vertices;
    p0 = p[0];
    const glm::dvec3 n = glm::normalize(normal);
    const glm::dvec3 helper = std::abs(n.x) < 0.9 ? glm::dvec3(1, 0, 0) : glm::dvec3(0, 1, 0);
    e1 = glm::normalize(glm::cross(n, helper));
    e2 = glm::cross(n, e1);
    // Least squares uv = K (a, b, 1): normal equations (X^T X) K^T = X^T UV.
    glm::dmat3 xtx(0.0);
    glm::dmat3x2 xtuv(0.0);  // columns: for a, b, 1
    for (std::size_t i = 0; i < p.size(); ++i) {
      const glm::dvec3 row(glm::dot(p[i] - p0, e1), glm::dot(p[i] - p0, e2), 1.0);
      xtx += glm::outerProduct(row, row);
      for (int c = 0; c < 3; ++c) xtuv[c] += row[c] * polygon.uvs[i];
    }
    const glm::dmat3 inv = glm::inverse(xtx);
    // K^T = inv * X^T UV, i.e. K's column c = sum_r inv[r][c] * xtuv[r] (xtx is symmetric).
    for (int c = 0; c < 3; ++c) {
      glm::dvec2 col(0.0);
      for (int r = 0; r < 3; ++r) col += inv[r][c] * xtuv[r];
      k[c] = col;
    }
  }

  glm::dvec2 uv_of(const glm::dvec3& p) const {
    const glm::dvec3 q = p - p0;
    return k[0] * glm::dot(q, e1) + k[1] * glm::dot(q, e2) + k[2];
  }
  glm::dvec2 duv_of(const glm::dvec3& dp) const {
    return k[0] * glm::dot(dp, e1) + k[1] * glm::dot(dp, e2);
  }

  ProjectiveUv projective() const {
    // The ray o + s d meets the plane at s = N / D, N = offset - n.o, D = n.d, and
    // uv = L(o + (N / D) d) = (L(o) D + N L_lin(d)) / D for the affine uv = L(P). With o fixed
    // (perspective) or d fixed (orthographic) numerator and denominator are affine in (x, y), so
    // their values at three window points give the coefficients exactly.
    const bool perspective = ox == glm::dvec3(0.0) && oy == glm::dvec3(0.0);
    const auto at = [&](double x, double y) {
      const glm::dvec3 o = o0 + x * ox + y * oy, d = d0 + x * dx + y * dy;
      const double n = offset - glm::dot(normal, o), den = glm::dot(normal, d);
      const glm::dvec2 uv = uv_of(o) * den + n * duv_of(d);
      return std::array<double, 4>{uv.x, uv.y, den, n};
    };
    const std::array<double, 4> a = at(0, 0), bx = at(1, 0), by = at(0, 1);
    const auto row = [&](std::size_t c) { return glm::dvec3(bx[c] - a[c], by[c] - a[c], a[c]); };
    ProjectiveUv p{row(0), row(1), row(2), glm::dvec3(0.0)};
    // Hit where s = N / D > 0: perspective N is constant, orthographic D is.
    const double sign = (perspective ? a[3] : a[2]) < 0 ? -1.0 : 1.0;
    p.u *= sign;
    p.v *= sign;
    p.w *= sign;
    p.front = perspective ? p.w : sign * row(3);
    return p;
  }
};

}  // namespace

SurfaceMapping::SurfaceMapping(const ViewTransform& view, const Polygon& polygon,
                               const ScreenPolygon& screen)
    : projective_(PlaneFit(view, polygon, screen).projective()) {}

namespace {
// The row loop, four lanes for the clones below and eight for AVX-512 (compiled for it).
namespace row_lanes_four {
namespace lanes = texel_lanes;
#include "texture/row_footprints_lanes.inc"
}  // namespace row_lanes_four
#if CGW_HAS_WIDE_LANES
CGW_BEGIN_WIDE_LANES
namespace row_lanes_eight {
namespace lanes = texel_lanes_wide;
#include "texture/row_footprints_lanes.inc"
}  // namespace row_lanes_eight
std::size_t projective_row_eight(const ProjectiveUv& p, int i0, double y, std::size_t n,
                                 const FootprintBuffer::Fields& to, std::size_t& valid) noexcept {
  return row_lanes_eight::projective_row<8>(p, i0, y, n, to, valid);
}
CGW_END_WIDE_LANES
#endif
}  // namespace

// Leaf code, compiled per instruction set (common/vector_clones.h): every textured pixel of a
// frame passes through here. Eight pixels at a time where the CPU has AVX-512
// (wide_lanes_enabled()), else four; the last few one at a time.
CGW_VECTOR_CLONES std::size_t SurfaceMapping::row_footprints(int i0, double y, std::size_t n,
                                                             FootprintBuffer& out) const noexcept {
  const ProjectiveUv p = projective_;
  n = std::min(n, out.capacity());
  const FootprintBuffer::Fields to = out.fields();
  std::size_t valid = 0;
#if CGW_HAS_WIDE_LANES
  std::size_t k = wide_lanes_enabled() ? projective_row_eight(p, i0, y, n, to, valid)
                                       : row_lanes_four::projective_row<4>(p, i0, y, n, to, valid);
#else
  std::size_t k = row_lanes_four::projective_row<4>(p, i0, y, n, to, valid);
#endif
  for (; k < n; ++k) {
    const double x = i0 + static_cast<double>(k) + 0.5;
    out.set(k, surface_detail::projective_footprint(p, x, y));
    if (valid == k && surface_detail::meets_plane(p, x, y)) ++valid;
  }
  return valid;
}

}  // namespace cgw
