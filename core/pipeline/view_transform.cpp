#include "pipeline/view_transform.h"

#include <cmath>
#include <glm/gtc/matrix_transform.hpp>
#include <numbers>

namespace cgw {

ViewTransform make_view_transform(const Camera& camera, int width, int height) {
  ViewTransform vt;
  vt.camera = camera;
  vt.width = width;
  vt.height = height;
  vt.view = glm::lookAt(camera.eye, camera.target, camera.up);
  const double aspect = static_cast<double>(width) / static_cast<double>(height);
  const double n = camera.near;
  const double f = camera.far;
  if (camera.projection == Projection::perspective) {
    vt.half_height = std::tan(camera.fovy_deg * std::numbers::pi / 360.0);
    vt.half_width = vt.half_height * aspect;
    vt.projection = glm::perspective(camera.fovy_deg * std::numbers::pi / 180.0, aspect, n, f);
  } else {
    vt.half_height = camera.ortho_height / 2.0;
    vt.half_width = vt.half_height * aspect;
    vt.projection =
        glm::ortho(-vt.half_width, vt.half_width, -vt.half_height, vt.half_height, n, f);
  }
  return vt;
}

glm::dvec3 clip_to_window(const ViewTransform& vt, const glm::dvec4& clip) {
  const glm::dvec3 ndc = glm::dvec3(clip) / clip.w;
  return {(ndc.x + 1.0) * 0.5 * vt.width, (1.0 - ndc.y) * 0.5 * vt.height, (ndc.z + 1.0) * 0.5};
}

EyeRay eye_ray_through(const ViewTransform& vt, double x, double y) {
  const double x_ndc = 2.0 * x / vt.width - 1.0;
  const double y_ndc = 1.0 - 2.0 * y / vt.height;
  if (vt.camera.projection == Projection::perspective) {
    return {{0.0, 0.0, 0.0}, {x_ndc * vt.half_width, y_ndc * vt.half_height, -1.0}};
  }
  return {{x_ndc * vt.half_width, y_ndc * vt.half_height, 0.0}, {0.0, 0.0, -1.0}};
}

double eye_depth_to_window(const ViewTransform& vt, double eye_depth) {
  const double n = vt.camera.near;
  const double f = vt.camera.far;
  if (vt.camera.projection == Projection::perspective) {
    // z_ndc = (f + n)/(f - n) - 2 f n / ((f - n) s)  =>  z_w = f (1 - n / s) / (f - n).
    return f * (1.0 - n / eye_depth) / (f - n);
  }
  return (eye_depth - n) / (f - n);
}

}  // namespace cgw
