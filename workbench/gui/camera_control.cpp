#include "gui/camera_control.h"

#include <algorithm>
#include <cmath>
#include <glm/gtc/constants.hpp>
#include <glm/gtc/matrix_transform.hpp>

namespace cgw::gui {
namespace {

constexpr double kMinPoleAngle = 0.01;  // radians between the view direction and up
constexpr double kMinDistance = 1e-6;
constexpr double kMaxDollyStep = 0.9;

glm::dvec3 rotate(const glm::dvec3& v, double angle, const glm::dvec3& axis) {
  return glm::dvec3(glm::rotate(glm::dmat4(1.0), angle, axis) * glm::dvec4(v, 0.0));
}

}  // namespace

Camera orbit(const Camera& camera, double yaw, double pitch) {
  Camera out = camera;
  const glm::dvec3 up = glm::normalize(camera.up);
  glm::dvec3 offset = camera.eye - camera.target;
  offset = rotate(offset, yaw, up);
  const double length = glm::length(offset);
  if (length < kMinDistance) return out;
  const double angle_to_up = std::acos(std::clamp(glm::dot(offset / length, up), -1.0, 1.0));
  const double limited =
      std::clamp(angle_to_up - pitch, kMinPoleAngle, glm::pi<double>() - kMinPoleAngle);
  const glm::dvec3 right = glm::cross(up, offset);
  if (glm::length(right) > kMinDistance)
    offset = rotate(offset, limited - angle_to_up, glm::normalize(right));
  out.eye = camera.target + offset;
  return out;
}

Camera pan(const Camera& camera, double dx, double dy) {
  Camera out = camera;
  const glm::dvec3 forward = camera.target - camera.eye;
  const double distance = glm::length(forward);
  if (distance < kMinDistance) return out;
  const glm::dvec3 right = glm::normalize(glm::cross(forward, camera.up));
  const glm::dvec3 up = glm::normalize(glm::cross(right, forward));
  const double view_height = camera.projection == Projection::orthographic
                                 ? camera.ortho_height
                                 : 2.0 * distance * std::tan(glm::radians(camera.fovy_deg) / 2.0);
  const glm::dvec3 move = (right * dx + up * dy) * view_height;
  out.eye += move;
  out.target += move;
  return out;
}

Camera dolly(const Camera& camera, double factor) {
  Camera out = camera;
  factor = std::min(factor, kMaxDollyStep);
  if (camera.projection == Projection::orthographic) {
    out.ortho_height = camera.ortho_height * (1.0 - factor);
    return out;
  }
  out.eye = camera.target + (camera.eye - camera.target) * (1.0 - factor);
  return out;
}

bool same_camera(const Camera& a, const Camera& b) {
  return a.projection == b.projection && a.eye == b.eye && a.target == b.target && a.up == b.up &&
         a.fovy_deg == b.fovy_deg && a.ortho_height == b.ortho_height && a.near == b.near &&
         a.far == b.far;
}

}  // namespace cgw::gui
