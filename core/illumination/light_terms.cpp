#include "illumination/light_terms.h"

#include <algorithm>
#include <cmath>
#include <numbers>

namespace cgw {

double attenuation(const Light& light, double d) {
  if (light.kind == LightKind::directional) return 1.0;
  return std::min(1.0 / (light.c0 + light.c1 * d + light.c2 * d * d), 1.0);
}

LightTerm light_term(const Light& light, const glm::dvec3& point) {
  LightTerm t;
  if (light.kind == LightKind::directional) {
    t.to_light = -light.direction;
    t.factor = 1.0;
    return t;
  }
  const glm::dvec3 d = light.position - point;
  t.distance = glm::length(d);
  if (t.distance == 0.0) return t;  // the light sits on the point: no direction, no light
  t.to_light = d / t.distance;
  t.factor = attenuation(light, t.distance);
  if (light.kind == LightKind::spot) {
    const double c = glm::dot(-t.to_light, light.direction);
    const double cutoff = std::cos(light.spot_cutoff_deg * std::numbers::pi / 180.0);
    t.factor *=
        c < cutoff ? 0.0 : (light.spot_exponent == 0.0 ? 1.0 : std::pow(c, light.spot_exponent));
  }
  return t;
}

}  // namespace cgw
