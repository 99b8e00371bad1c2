// Analytic surfaces (sphere, cylinder, torus about the y axis): their tessellation into polygons
// with exact vertex normals, and the exact surface itself, so that the shading reference can
// light the true surface at each pixel centre and measure what tessellation and interpolation
// cost.
#pragma once

#include <glm/glm.hpp>
#include <optional>
#include <vector>

#include "scene/scene.h"

namespace cgw {

// Polygons (triangles; ids, colours and materials left to the caller) whose vertices lie on the
// surface, with its exact normals and uvs (u around the axis, v along it), facing outwards.
std::vector<Polygon> tessellate(const AnalyticSurface& surface);

// The exact outward unit normal at a point on (or near) the surface.
glm::dvec3 surface_normal(const AnalyticSurface& surface, const glm::dvec3& p);

// The point of the surface closest to p (a surface point for p off it).
glm::dvec3 closest_surface_point(const AnalyticSurface& surface, const glm::dvec3& p);

// Implicit form f(p) = 0 on the surface (negative inside), for Newton's method along a ray.
double implicit_value(const AnalyticSurface& surface, const glm::dvec3& p);
glm::dvec3 implicit_gradient(const AnalyticSurface& surface, const glm::dvec3& p);

// Where the ray o + t d meets the exact surface near t0 (the tessellation's hit): Newton's method
// on f(o + t d) from t0. nullopt where it does not converge within kMaxNewtonSteps or lands more
// than `max_shift` from t0 (a ray through a polygon near the silhouette may miss the true surface).
inline constexpr int kMaxNewtonSteps = 32;
std::optional<double> exact_hit(const AnalyticSurface& surface, const glm::dvec3& o,
                                const glm::dvec3& d, double t0, double max_shift);

// How far a tessellation of `surface` can lie from it (its largest chord's sagitta, a bound for
// exact_hit's max_shift).
double tessellation_gap(const AnalyticSurface& surface);

}  // namespace cgw
