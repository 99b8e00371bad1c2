// World -> camera (eye) -> clip space -> canonical view volume -> window.
//
// The projection matrix is the course's "perspective turned into parallel projection": after the
// homogeneous divide the view frustum becomes the cube [-1,1]^3, where projection is parallel
// and visibility only compares z. Conventions are OpenGL's (right-handed eye space looking down
// -z, NDC z in [-1,1], window depth z_w = (z_ndc + 1) / 2 in [0,1], 0 = near).
#pragma once

#include <glm/glm.hpp>

#include "scene/scene.h"

namespace cgw {

struct ViewTransform {
  Camera camera;
  int width = 0;
  int height = 0;
  glm::dmat4 view{1.0};        // world -> eye
  glm::dmat4 projection{1.0};  // eye -> clip
  double half_width = 0.0;     // perspective: tan(fovy/2)*aspect; orthographic: view half-width
  double half_height = 0.0;    // perspective: tan(fovy/2); orthographic: view half-height
};

ViewTransform make_view_transform(const Camera& camera, int width, int height);

// Clip-space point -> window coordinates (x right, y down, pixels) and window depth.
glm::dvec3 clip_to_window(const ViewTransform& vt, const glm::dvec4& clip);

// A primary ray in eye space through window point (x, y): origin and direction, such that the
// point at parameter s is origin + s * direction and s is the eye-space depth (-z_eye).
struct EyeRay {
  glm::dvec3 origin;
  glm::dvec3 direction;
};
EyeRay eye_ray_through(const ViewTransform& vt, double x, double y);

// Eye-space depth (distance along the view axis) -> window depth in [0,1].
double eye_depth_to_window(const ViewTransform& vt, double eye_depth);

}  // namespace cgw
