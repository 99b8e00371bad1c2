// The pane model without the window (frame/pane_model.h): the probe's lighting at a pixel, term by
// term, against the illumination equation worked out by hand on a one-light scene, and against
// what phong shading gave the same pixels; and the probe's lines on a lit pane.
#include "frame/pane_model.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

#include "scene/scene_loader.h"

namespace {

using namespace cgw;

// A unit-facing square at z = 0 seen straight on; the centre pixel of the odd-sized image looks
// down the view axis, so its point is the origin, its normal +z and the vector to the eye +z.
constexpr const char* kOneLightScene = R"({
  "image": {"width": 33, "height": 33, "background": [0, 0, 0]},
  "camera": {"eye": [0, 0, 4], "target": [0, 0, 0], "fovy": 40},
  "ambient": [0.2, 0.2, 0.2],
  "materials": [{"name": "clay", "ambient": [0.1, 0.1, 0.1], "diffuse": [0.6, 0.5, 0.4],
                 "specular": [0.5, 0.5, 0.5], "exponent": 10}],
  "lights": [{"type": "point", "position": [1, 2, 3], "intensity": [0.9, 0.8, 0.7],
              "attenuation": [1, 0.1, 0.01]}],
  "polygons": [{"name": "square", "material": "clay",
                "vertices": [[-1, -1, 0], [1, -1, 0], [1, 1, 0], [-1, 1, 0]]}]
})";
constexpr int kCentre = 16;
constexpr double kTight = 1e-9;  // double arithmetic, the same operations in another order
constexpr double kFloat = 1e-6;  // the frame keeps colours as floats

Scene one_light_scene() { return parse_scene(kOneLightScene, "one_light.json", "."); }

Frame render(const Scene& scene, const std::string& shading, const std::string& illumination) {
  Recipe recipe;
  recipe.set(Stage::shading, shading);
  recipe.set(Stage::illumination, illumination);
  return render_frame(scene, build_screen_scene(scene), recipe);
}

void expect_near(const glm::dvec3& a, const glm::dvec3& b, double tolerance, const char* what) {
  EXPECT_NEAR(a.x, b.x, tolerance) << what;
  EXPECT_NEAR(a.y, b.y, tolerance) << what;
  EXPECT_NEAR(a.z, b.z, tolerance) << what;
}

TEST(LightingProbe, CentrePixelMatchesTheIlluminationEquationWorkedByHand) {
  const Scene scene = one_light_scene();
  const Frame frame = render(scene, "phong", "blinn");
  const auto p = describe_lighting_at(frame, scene, kCentre, kCentre);
  ASSERT_TRUE(p.has_value());
  EXPECT_EQ(p->id, 1u);
  EXPECT_EQ(p->polygon, "square");
  EXPECT_EQ(p->material, "clay");
  EXPECT_FALSE(p->textured);
  expect_near(p->position, {0, 0, 0}, kTight, "P");
  expect_near(p->normal, {0, 0, 1}, kTight, "N");
  expect_near(p->to_eye, {0, 0, 1}, kTight, "V");

  // By hand: the light at (1, 2, 3) from the origin.
  const double d = std::sqrt(14.0);
  const glm::dvec3 l = glm::dvec3(1, 2, 3) / d;
  const double n_dot_l = 3.0 / d;
  const glm::dvec3 r = glm::dvec3(-1, -2, 3) / d;  // 2 (N.L) N - L
  const glm::dvec3 h_sum = l + glm::dvec3(0, 0, 1);
  const glm::dvec3 h = h_sum / std::sqrt(glm::dot(h_sum, h_sum));
  const double f = 1.0 / (1.0 + 0.1 * d + 0.01 * d * d);
  // The file's numbers, as the loader keeps them.
  const Material& clay = scene.materials.at(0);
  EXPECT_NEAR(clay.kd.y, 0.5, kFloat);
  const glm::dvec3 ip = scene.lights.at(0).intensity, kd = clay.kd, ks = clay.ks, ka = clay.ka,
                   ia = scene.ambient;
  const glm::dvec3 diffuse = f * ip * kd * n_dot_l;
  const glm::dvec3 specular = f * ip * ks * std::pow(h.z, 10.0);  // N.H = H.z

  ASSERT_EQ(p->lights.size(), 1u);
  const LightAtPixel& light = p->lights[0];
  EXPECT_EQ(light.light, "light 0");
  EXPECT_EQ(light.kind, LightKind::point);
  EXPECT_NEAR(light.distance, d, kTight);
  expect_near(light.to_light, l, kTight, "L");
  expect_near(light.halfway, h, kTight, "H");
  expect_near(light.reflected, r, kTight, "R");
  EXPECT_NEAR(light.n_dot_l, n_dot_l, kTight);
  EXPECT_NEAR(light.r_dot_v, 3.0 / d, kTight);
  EXPECT_NEAR(light.n_dot_h, h.z, kTight);
  EXPECT_NEAR(light.attenuation, f, kTight);
  EXPECT_DOUBLE_EQ(light.cone, 1.0);
  EXPECT_TRUE(light.reaches);
  EXPECT_NEAR(light.specular_base, h.z, kTight) << "blinn raises N.H to n";
  expect_near(light.diffuse, diffuse, kTight, "diffuse");
  expect_near(light.specular, specular, kTight, "specular");
  expect_near(p->ambient, ia * ka, kTight, "Ia Ka");
  expect_near(p->total, ia * ka + diffuse + specular, kTight, "total");
  expect_near(p->shaded, p->total, kFloat, "phong shading's pixel");
}

TEST(LightingProbe, TotalIsWhatPhongShadingGaveEveryPixelForEveryModel) {
  const Scene scene = one_light_scene();
  for (const std::string model : {"lambert", "phong", "blinn"}) {
    SCOPED_TRACE(model);
    const Frame frame = render(scene, "phong", model);
    std::size_t covered = 0;
    for (int y = 0; y < frame.height(); ++y) {
      for (int x = 0; x < frame.width(); ++x) {
        const auto p = describe_lighting_at(frame, scene, x, y);
        if (!p) continue;
        ++covered;
        const glm::dvec3 sum =
            p->emission + p->ambient + p->lights[0].diffuse + p->lights[0].specular;
        expect_near(p->total, sum, kTight, "terms add up");
        expect_near(p->total, glm::dvec3(frame.color()[std::size_t(y * frame.width() + x)]), kFloat,
                    "pixel");
      }
    }
    EXPECT_GT(covered, 100u);
  }
  const auto lambert =
      describe_lighting_at(render(scene, "phong", "lambert"), scene, kCentre, kCentre);
  EXPECT_EQ(lambert->lights[0].specular, glm::dvec3(0.0)) << "lambert has no specular term";
  const auto phong = describe_lighting_at(render(scene, "phong", "phong"), scene, kCentre, kCentre);
  EXPECT_NEAR(phong->lights[0].specular_base, 3.0 / std::sqrt(14.0), kTight)
      << "phong raises R.V to n";
}

TEST(LightingProbe, SaysWhenALightMissesThePoint) {
  Scene scene = one_light_scene();
  scene.lights[0].position = {1, 2, -3};  // behind the square: lights its other side
  auto p = describe_lighting_at(render(scene, "phong", "blinn"), scene, kCentre, kCentre);
  ASSERT_TRUE(p);
  EXPECT_FALSE(p->lights[0].reaches);
  EXPECT_LT(p->lights[0].n_dot_l, 0.0);
  EXPECT_EQ(p->lights[0].diffuse, glm::dvec3(0.0));
  scene.lights[0] = Light{};
  scene.lights[0].kind = LightKind::spot;
  scene.lights[0].position = {0, 0, 3};
  scene.lights[0].direction = {0, 1, 0};  // pointing away: the origin is outside its 30 degrees
  p = describe_lighting_at(render(scene, "phong", "blinn"), scene, kCentre, kCentre);
  ASSERT_TRUE(p);
  EXPECT_EQ(p->lights[0].cone, 0.0);
  EXPECT_FALSE(p->lights[0].reaches);
  expect_near(p->total, p->emission + p->ambient, kTight, "ambient only");
  EXPECT_FALSE(describe_lighting_at(render(scene, "unlit", "blinn"), scene, kCentre, kCentre))
      << "an unlit frame has no surface buffer";
  const Frame flat = render(scene, "flat", "blinn");
  const SurfaceBuffer surface = build_surface_buffer(
      scene, build_screen_scene(scene), flat.visibility.frame, Interpolation::perspective);
  const auto at_flat = describe_lighting_at(flat, surface, scene, kCentre, kCentre);
  ASSERT_TRUE(at_flat) << "flat needs no buffer; the probe is given one";
  expect_near(at_flat->shaded,
              glm::dvec3(flat.color()[std::size_t(kCentre * flat.width() + kCentre)]), 0.0,
              "the flat pane's own colour");
  EXPECT_FALSE(describe_lighting_at(render(scene, "phong", "blinn"), scene, 0, 0))
      << "the background";
}

TEST(LightingProbe, ALitPanesProbeListsEachLightsTerms) {
  const Scene scene = one_light_scene();
  PaneRequest request;
  request.algorithm = "phong";
  request.scene_version = new_scene_version();
  request.record_trace = false;
  const std::atomic<bool> cancel{false};
  const auto out = run_pane(scene, *find_pane_family("shading"), request, cancel);
  ASSERT_TRUE(out && out->failure.empty());
  const std::vector<std::string> lines = out->probe(kCentre, kCentre);
  ASSERT_FALSE(lines.empty());
  EXPECT_EQ(lines[0].rfind("id 1 (square), depth ", 0), 0u) << lines[0];
  const auto has = [&](const std::string& start) {
    return std::any_of(lines.begin(), lines.end(),
                       [&](const std::string& l) { return l.rfind(start, 0) == 0; });
  };
  EXPECT_TRUE(has("light 0 (point, d 3.742, f(d) "));
  EXPECT_TRUE(has("  N.L 0.8018  R.V 0.8018  N.H "));
  EXPECT_TRUE(has("  diffuse ("));
  EXPECT_TRUE(has("  specular ("));
  EXPECT_TRUE(has("total ("));
  EXPECT_TRUE(has("P ("));
  EXPECT_TRUE(has("N (0.000 0.000 1.000)  V (0.000 0.000 1.000)"));
}

}  // namespace
