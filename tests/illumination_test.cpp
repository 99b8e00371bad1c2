// The illumination models against the notes' equation computed by hand: Lambert's cosine,
// Phong's (R.V)^n, Blinn's (N.H)^n, the attenuation f(d) = min(1 / (c0 + c1 d + c2 d^2), 1),
// a spot light's cone, and what each evaluation counts.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "illumination/illumination_model.h"
#include "illumination/light_terms.h"

namespace cgw {
namespace {

std::unique_ptr<IlluminationModel> model(const std::string& name) {
  return IlluminationRegistry::instance().get(name).create({});
}

Lighting one_light(const Light& light, glm::dvec3 ambient = glm::dvec3(0.0)) {
  return {{light}, ambient};
}

Light directional(glm::dvec3 travels, glm::dvec3 intensity = glm::dvec3(1.0)) {
  Light l;
  l.kind = LightKind::directional;
  l.direction = glm::normalize(travels);
  l.intensity = intensity;
  return l;
}

SurfacePointInput at_origin(glm::dvec3 normal, glm::dvec3 to_eye, Reflectance r) {
  return {glm::dvec3(0.0), glm::normalize(normal), glm::normalize(to_eye), r};
}

TEST(Illumination, LambertIsAmbientPlusTheCosineLaw) {
  Reflectance r;
  r.ka = glm::dvec3(0.5);
  r.kd = glm::dvec3(0.8, 0.4, 0.2);
  IlluminationCounts counts;
  // Light from 60 degrees off the normal: L.N = 1/2.
  const Light light =
      directional(-glm::dvec3(std::sin(std::numbers::pi / 3), 0, std::cos(std::numbers::pi / 3)),
                  glm::dvec3(1.0, 0.5, 2.0));
  const Illuminated lit = model("lambert")->evaluate(at_origin({0, 0, 1}, {0, 0, 1}, r),
                                                     one_light(light, glm::dvec3(0.2)), counts);
  const glm::dvec3 expected = 0.2 * r.ka + 0.5 * glm::dvec3(1.0, 0.5, 2.0) * r.kd;
  EXPECT_NEAR(glm::length(lit.color - expected), 0.0, 1e-15);
  EXPECT_EQ(lit.lights, 1);
  EXPECT_EQ(counts.evaluations, 1u);
  EXPECT_EQ(counts.pow_calls, 0u);
}

TEST(Illumination, ALightBehindTheSurfaceAddsNothing) {
  Reflectance r;
  r.kd = r.ks = glm::dvec3(1.0);
  IlluminationCounts counts;
  for (const std::string& name : IlluminationRegistry::instance().names()) {
    const Illuminated lit = model(name)->evaluate(at_origin({0, 0, 1}, {0, 0, 1}, r),
                                                  one_light(directional({0, 0, 1})), counts);
    EXPECT_EQ(lit.color, glm::dvec3(0.0)) << name;
    EXPECT_EQ(lit.lights, 0) << name;
  }
}

TEST(Illumination, PhongAndBlinnGiveKsInTheMirrorDirectionAndDifferOffIt) {
  Reflectance r;
  r.ks = glm::dvec3(0.6);
  r.exponent = 10;
  const Light light = directional({-1, 0, -1});  // L = (1, 0, 1)/sqrt 2
  IlluminationCounts counts;
  for (const char* name : {"phong", "blinn"}) {
    const Illuminated mirror =
        model(name)->evaluate(at_origin({0, 0, 1}, {-1, 0, 1}, r), one_light(light), counts);
    EXPECT_NEAR(mirror.color.x, 0.6, 1e-14) << name;
  }
  // Seen along the normal: R.V = cos 45 degrees, N.H = cos 22.5 degrees.
  const double phong = model("phong")
                           ->evaluate(at_origin({0, 0, 1}, {0, 0, 1}, r), one_light(light), counts)
                           .color.x;
  const double blinn = model("blinn")
                           ->evaluate(at_origin({0, 0, 1}, {0, 0, 1}, r), one_light(light), counts)
                           .color.x;
  EXPECT_NEAR(phong, 0.6 * std::pow(std::cos(std::numbers::pi / 4), 10), 1e-14);
  EXPECT_NEAR(blinn, 0.6 * std::pow(std::cos(std::numbers::pi / 8), 10), 1e-14);
  EXPECT_GT(blinn, phong);  // Blinn's highlight is the wider for the same n
  EXPECT_EQ(counts.pow_calls, 4u);
}

TEST(Illumination, AttenuationIsTheNotesFormulaCappedAtOne) {
  Light l;
  l.kind = LightKind::point;
  l.c0 = 0.5, l.c1 = 0.25, l.c2 = 0.125;
  EXPECT_DOUBLE_EQ(attenuation(l, 2.0), 1.0 / (0.5 + 0.5 + 0.5));
  EXPECT_DOUBLE_EQ(attenuation(l, 0.1), 1.0);  // 1 / 0.526... > 1: capped
  l.position = {0, 0, 4};
  const LightTerm t = light_term(l, glm::dvec3(0.0));
  EXPECT_EQ(t.to_light, glm::dvec3(0, 0, 1));
  EXPECT_DOUBLE_EQ(t.distance, 4.0);
  EXPECT_DOUBLE_EQ(t.factor, 1.0 / (0.5 + 1.0 + 2.0));
  EXPECT_DOUBLE_EQ(attenuation(directional({0, -1, 0}), 1e9), 1.0);
}

TEST(Illumination, ASpotLightsItsConeWithCosinePowerFalloffAndNothingOutside) {
  Light s;
  s.kind = LightKind::spot;
  s.position = {0, 0, 1};
  s.direction = {0, 0, -1};
  s.spot_cutoff_deg = 30;
  s.spot_exponent = 2;
  EXPECT_DOUBLE_EQ(light_term(s, {0, 0, 0}).factor, 1.0);
  const double inside = std::tan(20 * std::numbers::pi / 180);
  EXPECT_NEAR(light_term(s, {inside, 0, 0}).factor,
              std::pow(std::cos(20 * std::numbers::pi / 180), 2), 1e-15);
  const double outside = std::tan(31 * std::numbers::pi / 180);
  EXPECT_EQ(light_term(s, {outside, 0, 0}).factor, 0.0);
}

TEST(Illumination, LightsAddUpChannelByChannel) {
  Reflectance r;
  r.kd = glm::dvec3(1.0);
  Lighting lighting{{directional({0, 0, -1}, {1, 0, 0}), directional({0, 0, -1}, {0, 0.5, 0}),
                     directional({0, 0, -1}, {0, 0, 0.25})},
                    glm::dvec3(0.0)};
  IlluminationCounts counts;
  const Illuminated lit =
      model("lambert")->evaluate(at_origin({0, 0, 1}, {0, 0, 1}, r), lighting, counts);
  EXPECT_EQ(lit.color, glm::dvec3(1.0, 0.5, 0.25));
  EXPECT_EQ(lit.lights, 3);
  EXPECT_EQ(counts.light_terms, 3u);
}

TEST(Illumination, ASceneWithoutLightsIsLitByAHeadlight) {
  Scene scene;
  scene.camera.eye = {0, 0, 5};
  const Lighting l = scene_lighting(scene);
  ASSERT_EQ(l.lights.size(), 1u);
  EXPECT_EQ(l.lights[0].kind, LightKind::directional);
  EXPECT_EQ(l.lights[0].direction, glm::dvec3(0, 0, -1));
  EXPECT_EQ(l.ambient, scene.ambient);
}

TEST(Illumination, EveryModelIsRegisteredOnceWithASummary) {
  const auto& all = IlluminationRegistry::instance().all();
  ASSERT_FALSE(all.empty());
  for (const IlluminationInfo& info : all) {
    EXPECT_FALSE(info.summary.empty()) << info.name;
    EXPECT_NE(info.create({}), nullptr) << info.name;
  }
}

}  // namespace
}  // namespace cgw
