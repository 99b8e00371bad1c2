#include "geometry/analytic_surface.h"

#include <cmath>
#include <numbers>

namespace cgw {

namespace {
constexpr double kTwoPi = 2.0 * std::numbers::pi;

struct SurfacePoint {
  glm::dvec3 position, normal;
  glm::dvec2 uv;
};

// The parametrisation: (a, b) in [0, 1]^2, a around the y axis, b along the surface's other
// direction (pole to pole, bottom to top, around the tube).
SurfacePoint point_at(const AnalyticSurface& s, double a, double b) {
  const double phi = kTwoPi * a;
  const glm::dvec3 around(std::cos(phi), 0.0, std::sin(phi));
  SurfacePoint p;
  p.uv = {a, b};
  switch (s.kind) {
    case SurfaceKind::sphere: {
      const double theta = std::numbers::pi * b;  // 0 at the top (+y)
      p.normal = std::sin(theta) * around + glm::dvec3(0.0, std::cos(theta), 0.0);
      p.position = s.center + s.radius * p.normal;
      break;
    }
    case SurfaceKind::cylinder:
      p.normal = around;
      p.position = s.center + s.radius * around + glm::dvec3(0.0, (b - 0.5) * s.height, 0.0);
      break;
    case SurfaceKind::torus: {
      const double tube = kTwoPi * b;
      p.normal = std::cos(tube) * around + glm::dvec3(0.0, std::sin(tube), 0.0);
      p.position = s.center + s.major_radius * around + s.radius * p.normal;
      break;
    }
  }
  return p;
}

// Both poles of a sphere are single points: the grid's triangles there that have two corners at
// the pole have no area and are not emitted.
bool collapsed(const AnalyticSurface& s, int row) {
  return s.kind == SurfaceKind::sphere && (row == 0 || row == s.stacks);
}

void add_triangle(std::vector<Polygon>& out, const AnalyticSurface& s, const SurfacePoint& a,
                  const SurfacePoint& b, const SurfacePoint& c) {
  Polygon p;
  p.vertices = {a.position, b.position, c.position};
  p.normals = {a.normal, b.normal, c.normal};
  p.uvs = {a.uv, b.uv, c.uv};
  // Outward (counter-clockwise seen from outside), judged against the exact normal at the centroid.
  const glm::dvec3 face = glm::cross(b.position - a.position, c.position - a.position);
  const glm::dvec3 centroid = (a.position + b.position + c.position) / 3.0;
  if (glm::dot(face, surface_normal(s, centroid)) < 0) {
    std::swap(p.vertices[1], p.vertices[2]);
    std::swap(p.normals[1], p.normals[2]);
    std::swap(p.uvs[1], p.uvs[2]);
  }
  out.push_back(std::move(p));
}
}  // namespace

std::vector<Polygon> tessellate(const AnalyticSurface& s) {
  std::vector<Polygon> out;
  for (int row = 0; row < s.stacks; ++row) {
    const double b0 = double(row) / s.stacks, b1 = double(row + 1) / s.stacks;
    for (int col = 0; col < s.slices; ++col) {
      const double a0 = double(col) / s.slices, a1 = double(col + 1) / s.slices;
      const SurfacePoint p00 = point_at(s, a0, b0), p10 = point_at(s, a1, b0);
      const SurfacePoint p01 = point_at(s, a0, b1), p11 = point_at(s, a1, b1);
      if (!collapsed(s, row)) add_triangle(out, s, p00, p10, p11);
      if (!collapsed(s, row + 1)) add_triangle(out, s, p00, p11, p01);
    }
  }
  return out;
}

glm::dvec3 surface_normal(const AnalyticSurface& s, const glm::dvec3& p) {
  const glm::dvec3 q = p - s.center;
  switch (s.kind) {
    case SurfaceKind::sphere:
      return glm::normalize(q);
    case SurfaceKind::cylinder:
      return glm::normalize(glm::dvec3(q.x, 0.0, q.z));
    case SurfaceKind::torus: {
      const glm::dvec3 ring = s.major_radius * glm::normalize(glm::dvec3(q.x, 0.0, q.z));
      return glm::normalize(q - ring);
    }
  }
  return glm::normalize(q);
}

glm::dvec3 closest_surface_point(const AnalyticSurface& s, const glm::dvec3& p) {
  const glm::dvec3 q = p - s.center;
  switch (s.kind) {
    case SurfaceKind::sphere:
      return s.center + s.radius * glm::normalize(q);
    case SurfaceKind::cylinder: {
      const double half = 0.5 * s.height;
      return s.center + s.radius * glm::normalize(glm::dvec3(q.x, 0.0, q.z)) +
             glm::dvec3(0.0, glm::clamp(q.y, -half, half), 0.0);
    }
    case SurfaceKind::torus: {
      const glm::dvec3 ring = s.major_radius * glm::normalize(glm::dvec3(q.x, 0.0, q.z));
      return s.center + ring + s.radius * glm::normalize(q - ring);
    }
  }
  return p;
}

double implicit_value(const AnalyticSurface& s, const glm::dvec3& p) {
  const glm::dvec3 q = p - s.center;
  const double r2 = s.radius * s.radius;
  switch (s.kind) {
    case SurfaceKind::sphere:
      return glm::dot(q, q) - r2;
    case SurfaceKind::cylinder:
      return q.x * q.x + q.z * q.z - r2;
    case SurfaceKind::torus: {
      // (|q|^2 + R^2 - r^2)^2 - 4 R^2 (x^2 + z^2)
      const double big2 = s.major_radius * s.major_radius;
      const double k = glm::dot(q, q) + big2 - r2;
      return k * k - 4.0 * big2 * (q.x * q.x + q.z * q.z);
    }
  }
  return 0.0;
}

glm::dvec3 implicit_gradient(const AnalyticSurface& s, const glm::dvec3& p) {
  const glm::dvec3 q = p - s.center;
  switch (s.kind) {
    case SurfaceKind::sphere:
      return 2.0 * q;
    case SurfaceKind::cylinder:
      return {2.0 * q.x, 0.0, 2.0 * q.z};
    case SurfaceKind::torus: {
      const double big2 = s.major_radius * s.major_radius;
      const double k = glm::dot(q, q) + big2 - s.radius * s.radius;
      return 4.0 * k * q - 8.0 * big2 * glm::dvec3(q.x, 0.0, q.z);
    }
  }
  return q;
}

std::optional<double> exact_hit(const AnalyticSurface& s, const glm::dvec3& o, const glm::dvec3& d,
                                double t0, double max_shift) {
  double t = t0;
  const double tolerance =
      1e-13 * (std::abs(t0) + glm::length(o - s.center) + s.radius + s.major_radius);
  for (int step = 0; step < kMaxNewtonSteps; ++step) {
    const glm::dvec3 p = o + t * d;
    const double slope = glm::dot(implicit_gradient(s, p), d);
    if (slope == 0.0 || !std::isfinite(slope)) return std::nullopt;
    const double dt = implicit_value(s, p) / slope;
    t -= dt;
    if (!std::isfinite(t) || std::abs(t - t0) * glm::length(d) > max_shift) return std::nullopt;
    if (std::abs(dt) <= tolerance) {
      if (s.kind == SurfaceKind::cylinder && std::abs((o + t * d - s.center).y) > 0.5 * s.height)
        return std::nullopt;
      return t;
    }
  }
  return std::nullopt;
}

double tessellation_gap(const AnalyticSurface& s) {
  // A chord spanning angle a on a circle of radius r lies r (1 - cos(a/2)) inside it at most.
  const auto sagitta = [](double r, double angle) { return r * (1.0 - std::cos(0.5 * angle)); };
  const double around = kTwoPi / s.slices;
  switch (s.kind) {
    case SurfaceKind::sphere:
      return sagitta(s.radius, around) + sagitta(s.radius, std::numbers::pi / s.stacks);
    case SurfaceKind::cylinder:
      return sagitta(s.radius, around);
    case SurfaceKind::torus:
      return sagitta(s.major_radius + s.radius, around) + sagitta(s.radius, kTwoPi / s.stacks);
  }
  return s.radius;
}

}  // namespace cgw
