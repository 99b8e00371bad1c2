// What reaches a surface point from one light, shared by every illumination model: the unit
// vector towards the light, the notes' distance attenuation f(d) = min(1 / (c0 + c1 d + c2 d^2), 1)
// (none for a directional light), and a spot light's cone: 0 outside the cutoff angle, else
// cos(angle)^exponent (OpenGL's GL_SPOT_CUTOFF / GL_SPOT_EXPONENT).
#pragma once

#include <glm/glm.hpp>

#include "scene/scene.h"

namespace cgw {

struct LightTerm {
  glm::dvec3 to_light{0.0};  // unit
  double distance = 0.0;     // 0 for a directional light
  double factor = 0.0;       // f(d) times the cone; Ip is multiplied in by the caller
};

double attenuation(const Light& light, double distance);
LightTerm light_term(const Light& light, const glm::dvec3& point);

}  // namespace cgw
