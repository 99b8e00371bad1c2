#include "raytrace/optics.h"

#include <algorithm>
#include <cmath>
#include <numbers>

namespace cgw {

glm::dvec3 reflect_direction(const glm::dvec3& d, const glm::dvec3& normal) {
  return d - 2.0 * glm::dot(normal, d) * normal;
}

std::optional<Refraction> refract_direction(const glm::dvec3& d, const glm::dvec3& normal,
                                            double eta) {
  const glm::dvec3 i = -d;
  const double cos_i = glm::dot(normal, i);
  const double sin2_t = eta * eta * std::max(0.0, 1.0 - cos_i * cos_i);
  if (sin2_t > 1.0) return std::nullopt;
  const double cos_t = std::sqrt(1.0 - sin2_t);
  return Refraction{(eta * cos_i - cos_t) * normal - eta * i, cos_i, cos_t};
}

double critical_angle_deg(double n1, double n2) {
  if (n2 >= n1) return 90.0;
  return std::asin(n2 / n1) * 180.0 / std::numbers::pi;
}

std::string_view to_string(FresnelMode mode) {
  switch (mode) {
    case FresnelMode::none:
      return "none";
    case FresnelMode::exact:
      return "exact";
    case FresnelMode::schlick:
      return "schlick";
  }
  return "none";
}

std::optional<FresnelMode> fresnel_mode_from_string(std::string_view name) {
  for (FresnelMode m : {FresnelMode::none, FresnelMode::exact, FresnelMode::schlick}) {
    if (to_string(m) == name) return m;
  }
  return std::nullopt;
}

FresnelSplit fresnel_exact(double cos_i, double n1, double n2) {
  cos_i = std::clamp(cos_i, 0.0, 1.0);
  const double sin2_t = (n1 / n2) * (n1 / n2) * (1.0 - cos_i * cos_i);
  if (sin2_t >= 1.0) return {1.0, 0.0};
  const double cos_t = std::sqrt(1.0 - sin2_t);
  const double rs = (n1 * cos_i - n2 * cos_t) / (n1 * cos_i + n2 * cos_t);
  const double rp = (n2 * cos_i - n1 * cos_t) / (n2 * cos_i + n1 * cos_t);
  const double ts = 2.0 * n1 * cos_i / (n1 * cos_i + n2 * cos_t);
  const double tp = 2.0 * n1 * cos_i / (n2 * cos_i + n1 * cos_t);
  // Transmitted power: the amplitude squared times the ratio of the beams' cross-sections and
  // speeds. At grazing incidence (cos_i = 0) everything is reflected.
  const double beam = cos_i > 0.0 ? (n2 * cos_t) / (n1 * cos_i) : 0.0;
  return {0.5 * (rs * rs + rp * rp), 0.5 * (ts * ts + tp * tp) * beam};
}

FresnelSplit fresnel_schlick(double cos_i, double n1, double n2) {
  cos_i = std::clamp(cos_i, 0.0, 1.0);
  double cosine = cos_i;
  if (n1 > n2) {
    const double sin2_t = (n1 / n2) * (n1 / n2) * (1.0 - cos_i * cos_i);
    if (sin2_t >= 1.0) return {1.0, 0.0};
    cosine = std::sqrt(1.0 - sin2_t);
  }
  const double r0 = ((n1 - n2) / (n1 + n2)) * ((n1 - n2) / (n1 + n2));
  const double r = r0 + (1.0 - r0) * std::pow(1.0 - cosine, 5.0);
  return {r, 1.0 - r};
}

}  // namespace cgw
