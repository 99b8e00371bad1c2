// The one ray/triangle test of the world-space casters (accel/world_rays.h): watertight, after
// Woop, Benthin and Wald, "Watertight Ray/Triangle Intersection", JCGT 2(1), 2013.
//
//  1. ray space: translate the vertices by the ray's origin, then shear and scale them so that
//     the ray runs along +z from (0, 0, 0) (its dominant axis kz becomes z);
//  2. edge functions: U, V, W, twice the signed areas of the sheared triangle's edges b c, c a
//     and a b seen from the origin; the ray meets the triangle when all three have one sign;
//  3. an edge function that rounds to exactly zero is computed again exactly in sign (a
//     difference of products with fused multiply-adds), as the paper recomputes it in double;
//  4. depth: t = (U a_z + V b_z + W c_z) / (U + V + W), barycentrics U, V, W over their sum.
//
// Why it is watertight: an edge shared by two triangles is the same two vertices, sheared
// by the same numbers, so its edge function in one triangle is exactly the negation of the
// other's (x y' - y x' = -(x' y - y' x) in IEEE arithmetic, and step 3 keeps the exact sign).
// A ray through the edge is therefore on the inside of at least one of the two, never outside
// both; on it exactly (zero), both report the hit and the casters' tie rule picks one.
// Everything is in double; the test accepts both windings (no back-face culling).
#pragma once

#include <cmath>
#include <cstdint>
#include <glm/glm.hpp>
#include <utility>

namespace cgw {

// What step 1 needs from the ray, computed once per ray.
struct RaySpace {
  glm::dvec3 origin{0.0};
  int kx = 0, ky = 1, kz = 2;           // kz: the direction's largest component
  double sx = 0.0, sy = 0.0, sz = 1.0;  // shear of x and y by z, and the scale of z

  RaySpace() = default;
  RaySpace(const glm::dvec3& o, const glm::dvec3& d) : origin(o) {
    const glm::dvec3 m = glm::abs(d);
    kz = m.x >= m.y && m.x >= m.z ? 0 : (m.y >= m.z ? 1 : 2);
    kx = kz == 2 ? 0 : kz + 1;
    ky = kx == 2 ? 0 : kx + 1;
    if (d[kz] < 0.0) std::swap(kx, ky);  // keeps the winding, so the signs of U, V, W mean the same
    sx = d[kx] / d[kz];
    sy = d[ky] / d[kz];
    sz = 1.0 / d[kz];
  }
};

// x0 y1 - y0 x1 with the exact sign (Kahan's difference of products: w is rounded, e is its
// rounding error exactly, so the result is zero only when the products are equal).
inline double exact_sign_edge(double x0, double y0, double x1, double y1) {
  const double w = y0 * x1;
  const double e = std::fma(-y0, x1, w);
  const double f = std::fma(x0, y1, -w);
  return f + e;
}

struct TriangleHit {
  double t = 0.0;
  double b1 = 0.0, b2 = 0.0;  // barycentrics of vertices b and c (a's is 1 - b1 - b2)
};

// The ray of `ray` against triangle a b c, for t strictly inside (t_min, t_max). A triangle of
// zero area, or one seen edge on (U + V + W = 0), is missed.
inline bool intersect_triangle(const RaySpace& ray, const glm::dvec3& a, const glm::dvec3& b,
                               const glm::dvec3& c, double t_min, double t_max, TriangleHit& hit) {
  // 1. Ray space. (Read through pointers: a vector indexed by a run-time axis would be spilled.)
  const double* pa = &a.x;
  const double* pb = &b.x;
  const double* pc = &c.x;
  const double* po = &ray.origin.x;
  const int kx = ray.kx, ky = ray.ky, kz = ray.kz;
  const double Az = pa[kz] - po[kz], Bz = pb[kz] - po[kz], Cz = pc[kz] - po[kz];
  const double ax = (pa[kx] - po[kx]) - ray.sx * Az, ay = (pa[ky] - po[ky]) - ray.sy * Az;
  const double bx = (pb[kx] - po[kx]) - ray.sx * Bz, by = (pb[ky] - po[ky]) - ray.sy * Bz;
  const double cx = (pc[kx] - po[kx]) - ray.sx * Cz, cy = (pc[ky] - po[ky]) - ray.sy * Cz;
  // 2. Edge functions, and 3. an exactly zero one again, exactly. Only the zero ones: a
  // non-zero one must keep its rounded value, which its neighbour across the edge sees negated.
  // Two of opposite signs already mean a miss.
  double u = cx * by - cy * bx;
  if (u == 0.0) u = exact_sign_edge(cx, cy, bx, by);
  double v = ax * cy - ay * cx;
  if (v == 0.0) v = exact_sign_edge(ax, ay, cx, cy);
  if ((u < 0.0 && v > 0.0) || (u > 0.0 && v < 0.0)) return false;
  double w = bx * ay - by * ax;
  if (w == 0.0) w = exact_sign_edge(bx, by, ax, ay);
  if ((u < 0.0 || v < 0.0 || w < 0.0) && (u > 0.0 || v > 0.0 || w > 0.0)) return false;
  const double det = u + v + w;
  if (det == 0.0) return false;
  // 4. Depth and barycentrics.
  const double az = ray.sz * Az, bz = ray.sz * Bz, cz = ray.sz * Cz;
  const double t = (u * az + v * bz + w * cz) / det;
  if (!(t > t_min && t < t_max)) return false;
  hit.t = t;
  hit.b1 = v / det;
  hit.b2 = w / det;
  return true;
}

}  // namespace cgw
