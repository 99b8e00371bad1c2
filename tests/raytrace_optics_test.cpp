// The optics of the ray tracer (raytrace/optics.h): the mirror and Snell's law in the vector
// forms the course gives, total internal reflection at the critical angle, and the Fresnel split.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "raytrace/optics.h"

namespace cgw {
namespace {

constexpr double kPi = std::numbers::pi;
const glm::dvec3 kUp(0.0, 1.0, 0.0);

// A unit direction travelling down onto the plane y = 0 at `deg` from the normal.
glm::dvec3 incoming(double deg) {
  const double a = deg * kPi / 180.0;
  return {std::sin(a), -std::cos(a), 0.0};
}

TEST(RayOptics, ReflectionMirrorsTheDirectionAboutTheNormal) {
  for (double deg : {0.0, 10.0, 45.0, 80.0, 89.9}) {
    const glm::dvec3 d = incoming(deg);
    const glm::dvec3 r = reflect_direction(d, kUp);
    EXPECT_NEAR(r.x, d.x, 1e-15) << deg;   // the tangential part stays
    EXPECT_NEAR(r.y, -d.y, 1e-15) << deg;  // the normal part turns round
    EXPECT_NEAR(glm::length(r), 1.0, 1e-15);
    // Either side's normal gives the same mirror.
    const glm::dvec3 r2 = reflect_direction(d, -kUp);
    EXPECT_NEAR(glm::length(r - r2), 0.0, 1e-15);
  }
}

TEST(RayOptics, RefractionObeysSnellsLawInTheNotesVectorForm) {
  for (double n2 : {1.33, 1.5, 2.4}) {
    for (double deg : {0.0, 15.0, 30.0, 60.0, 85.0}) {
      const glm::dvec3 d = incoming(deg);
      const double eta = 1.0 / n2;
      const auto t = refract_direction(d, kUp, eta);
      ASSERT_TRUE(t) << "air into a denser medium never reflects totally";
      EXPECT_NEAR(glm::length(t->direction), 1.0, 1e-14);
      EXPECT_LT(t->direction.y, 0.0);           // it crosses the surface
      EXPECT_NEAR(t->direction.z, 0.0, 1e-15);  // in the plane of d and N
      const double sin_t = t->direction.x;      // |N x T|
      EXPECT_NEAR(1.0 * std::sin(deg * kPi / 180.0), n2 * sin_t, 1e-14) << n2 << " " << deg;
      EXPECT_NEAR(t->cos_t, -t->direction.y, 1e-14);
      // T = (eta cos_i - cos_t) N - eta I, with I = -d.
      const glm::dvec3 notes = (eta * t->cos_i - t->cos_t) * kUp - eta * (-d);
      EXPECT_NEAR(glm::length(notes - t->direction), 0.0, 1e-15);
      // The way back: leaving the medium along -T comes out along -d.
      const auto back = refract_direction(-t->direction, -kUp, n2);
      ASSERT_TRUE(back);
      EXPECT_NEAR(glm::length(back->direction + d), 0.0, 1e-13);
    }
  }
}

TEST(RayOptics, GlassReflectsTotallyBeyondItsCriticalAngleOf41_81Degrees) {
  const double critical = critical_angle_deg(1.5, 1.0);
  EXPECT_NEAR(critical, 41.8103148958, 1e-9);
  EXPECT_EQ(critical_angle_deg(1.0, 1.5), 90.0);  // no critical angle entering glass
  const double eta = 1.5;                         // leaving glass into air
  EXPECT_TRUE(refract_direction(incoming(critical - 1e-6), kUp, eta));
  EXPECT_FALSE(refract_direction(incoming(critical + 1e-6), kUp, eta));
  EXPECT_FALSE(refract_direction(incoming(60.0), kUp, eta));
  // Just below it the transmitted ray grazes the surface.
  const auto grazing = refract_direction(incoming(critical - 1e-9), kUp, eta);
  ASSERT_TRUE(grazing);
  EXPECT_LT(grazing->cos_t, 1e-3);
  // Water's: asin(1 / 1.33).
  EXPECT_NEAR(critical_angle_deg(1.33, 1.0), 48.753466, 1e-6);
}

TEST(RayOptics, ExactFresnelConservesEnergyToOnePartIn1e12) {
  for (const auto& [n1, n2] :
       {std::pair{1.0, 1.5}, {1.5, 1.0}, {1.0, 1.33}, {1.33, 1.0}, {1.33, 1.5}, {2.4, 1.0}}) {
    for (int k = 0; k <= 900; ++k) {
      const double deg = k * 0.1;
      const FresnelSplit f = fresnel_exact(std::cos(deg * kPi / 180.0), n1, n2);
      EXPECT_NEAR(f.reflected + f.transmitted, 1.0, 1e-12) << n1 << "->" << n2 << " at " << deg;
      EXPECT_GE(f.reflected, 0.0);
      EXPECT_GE(f.transmitted, 0.0);
    }
  }
}

TEST(RayOptics, ExactFresnelHasItsKnownValues) {
  // Normal incidence: ((n1 - n2) / (n1 + n2))^2, 4% for glass, either way.
  EXPECT_NEAR(fresnel_exact(1.0, 1.0, 1.5).reflected, 0.04, 1e-15);
  EXPECT_NEAR(fresnel_exact(1.0, 1.5, 1.0).reflected, 0.04, 1e-15);
  // Brewster's angle atan(n2 / n1): the p-polarised part vanishes, R = rs^2 / 2 =
  // ((n^2 - 1) / (n^2 + 1))^2 / 2.
  const double brewster = std::atan(1.5);
  const double rs = (1.5 * 1.5 - 1.0) / (1.5 * 1.5 + 1.0);
  EXPECT_NEAR(fresnel_exact(std::cos(brewster), 1.0, 1.5).reflected, rs * rs / 2.0, 1e-14);
  // Grazing incidence reflects everything; beyond the critical angle too.
  EXPECT_NEAR(fresnel_exact(0.0, 1.0, 1.5).reflected, 1.0, 1e-15);
  const FresnelSplit tir = fresnel_exact(std::cos(50.0 * kPi / 180.0), 1.5, 1.0);
  EXPECT_EQ(tir.reflected, 1.0);
  EXPECT_EQ(tir.transmitted, 0.0);
}

TEST(RayOptics, SchlickUsesTheAngleInTheLessDenseMediumSoItReachesOneAtTheCriticalAngle) {
  EXPECT_NEAR(fresnel_schlick(1.0, 1.0, 1.5).reflected, 0.04, 1e-15);
  EXPECT_NEAR(fresnel_schlick(0.0, 1.0, 1.5).reflected, 1.0, 1e-15);
  // Inside glass just below the critical angle: cos(theta_t) -> 0, so R -> 1 continuously (with
  // cos(theta_i) = 0.745 it would be 0.04 + 0.96 * 0.255^5 = 0.041).
  const double below = (critical_angle_deg(1.5, 1.0) - 1e-6) * kPi / 180.0;
  EXPECT_GT(fresnel_schlick(std::cos(below), 1.5, 1.0).reflected, 0.99);
  EXPECT_EQ(fresnel_schlick(std::cos(50.0 * kPi / 180.0), 1.5, 1.0).reflected, 1.0);
  // Close to the exact curve at small angles, and below it further out (at 60 degrees 0.070
  // against 0.089: the approximation's known shortfall near Brewster's angle).
  for (double deg : {0.0, 20.0, 40.0}) {
    const double c = std::cos(deg * kPi / 180.0);
    EXPECT_NEAR(fresnel_schlick(c, 1.0, 1.5).reflected, fresnel_exact(c, 1.0, 1.5).reflected, 0.01)
        << deg;
  }
  const double c60 = std::cos(60.0 * kPi / 180.0);
  EXPECT_NEAR(fresnel_schlick(c60, 1.0, 1.5).reflected, 0.07, 1e-12);
  EXPECT_NEAR(fresnel_exact(c60, 1.0, 1.5).reflected, 0.0892, 1e-4);
}

}  // namespace
}  // namespace cgw
