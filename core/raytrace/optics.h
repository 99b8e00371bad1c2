// The optics of Whitted's ray tracer: mirror reflection, refraction by Snell's law, total internal
// reflection, and the Fresnel split of a dielectric surface.
//
// Conventions (the notes leave them open):
//   d    the unit direction the incoming ray travels (towards the surface);
//   I    = -d, the unit vector from the surface back along the incoming ray (the notes' I);
//   N    the unit normal on the side the ray comes from, so that cos(theta_i) = N . I > 0;
//   eta  = n1 / n2, the index of the medium the ray is in over the index of the one it enters.
// Then R = d - 2 (N . d) N (the notes' R = I - 2 (N . I) N written for the travelling direction),
// and T = (eta cos(theta_i) - cos(theta_t)) N - eta I with cos(theta_t) = sqrt(1 - eta^2 (1 -
// cos^2(theta_i))); where eta^2 (1 - cos^2(theta_i)) > 1, sin(theta_t) would exceed 1: total
// internal reflection, no transmitted ray (only possible when eta > 1, leaving the denser medium).
#pragma once

#include <glm/glm.hpp>
#include <optional>
#include <string_view>

namespace cgw {

// Mirror reflection of the travelling direction d about N (either side's normal gives the same).
glm::dvec3 reflect_direction(const glm::dvec3& d, const glm::dvec3& normal);

struct Refraction {
  glm::dvec3 direction{0.0};  // unit when d and N are
  double cos_i = 1.0;         // N . I
  double cos_t = 1.0;         // -N . T, the angle inside the medium entered
};
// Nullopt: total internal reflection.
std::optional<Refraction> refract_direction(const glm::dvec3& d, const glm::dvec3& normal,
                                            double eta);

// The critical angle of a medium of index n1 against one of index n2 < n1, in degrees
// (asin(n2 / n1)); 90 where there is none (n2 >= n1).
double critical_angle_deg(double n1, double n2);

// How a dielectric surface divides the light between the reflected and the transmitted ray.
enum class FresnelMode {
  none,     // the notes' constant Ks and Kt, whatever the angle
  exact,    // the unpolarised Fresnel equations: the mean of the s and p reflectances
  schlick,  // Schlick 1994: R0 + (1 - R0)(1 - cos)^5, cos taken in the less dense medium
};
std::string_view to_string(FresnelMode mode);
std::optional<FresnelMode> fresnel_mode_from_string(std::string_view name);

struct FresnelSplit {
  double reflected = 0.0;
  double transmitted = 1.0;
};
// Exact Fresnel for light going from index n1 into n2 at cos(theta_i) = cos_i; the transmitted
// share comes from the transmission coefficients themselves (t^2 n2 cos_t / (n1 cos_i)), not as
// 1 - R, so that R + T = 1 is a property the formulas must show. Total internal reflection: 1, 0.
FresnelSplit fresnel_exact(double cos_i, double n1, double n2);
// Schlick's approximation with cos(theta_t) used when n1 > n2 (inside the denser medium, where
// the cosine of the incident angle would make R jump at the critical angle); T = 1 - R.
FresnelSplit fresnel_schlick(double cos_i, double n1, double n2);

}  // namespace cgw
