// The reference's depth decision, shared by every algorithm that must agree with it bit for
// bit: the eye ray through a pixel centre meets each polygon's eye-space plane; nearer wins,
// an exact tie goes to the lower id (depth_wins). Window-depth planes (DepthPlane) agree with it
// except where two depths are closer than their rounding; algorithms compare planes first and
// hand such near-ties to ray_depth_wins(), so there is one rule and one piece of code for it.
#pragma once

#include "pipeline/screen_scene.h"

namespace cgw {

inline EyeRay sample_ray(const ViewTransform& vt, int i, int j) {
  return eye_ray_through(vt, i + 0.5, j + 0.5);
}

// The ray's parameter where it meets the plane dot(eye_normal, P) = eye_offset: eye-space
// depth along the ray.
inline double ray_depth(const glm::dvec3& eye_normal, double eye_offset, const EyeRay& ray) {
  return (eye_offset - glm::dot(eye_normal, ray.origin)) / glm::dot(eye_normal, ray.direction);
}
// The same for a polygon's plane.
inline double ray_depth(const ScreenPolygon& poly, const EyeRay& ray) {
  return ray_depth(poly.eye_normal, poly.eye_offset, ray);
}

// Is `a` seen in front of `b` along the ray?
inline bool ray_depth_wins(const ScreenPolygon& a, const ScreenPolygon& b, const EyeRay& ray) {
  return depth_wins(ray_depth(a, ray), a.id, ray_depth(b, ray), b.id);
}

}  // namespace cgw
