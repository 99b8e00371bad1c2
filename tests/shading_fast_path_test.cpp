// The per-pixel fast path (phong:precision=float) against the readable double-precision one: the
// same image within one 8-bit step everywhere, the same counters, for every model it knows, with
// every kind of light, far from the origin too.
#include <gtest/gtest.h>

#include <filesystem>

#include "frame/render_frame.h"
#include "scene/scene_loader.h"
#include "shading/phong_float.h"

namespace cgw {
namespace {

Frame render(const Scene& scene, const ScreenScene& screen, const std::string& shading,
             const std::string& illumination) {
  Recipe r;
  r.set(Stage::shading, shading);
  r.set(Stage::illumination, illumination);
  return render_frame(scene, screen, r);
}

void expect_same_frame(const Scene& scene, const std::string& illumination) {
  const ScreenScene screen = build_screen_scene(scene);
  const Frame readable = render(scene, screen, "phong", illumination);
  const Frame fast = render(scene, screen, "phong:precision=float:threads=2", illumination);
  const FrameComparison c = compare_frames(fast, readable);
  EXPECT_EQ(c.error.within_one_step, 1.0) << scene.source << " " << illumination;
  EXPECT_LE(c.error.max_error, 1.0 / 255 + 1e-9) << scene.source << " " << illumination;
  EXPECT_EQ(fast.shaded.lights, readable.shaded.lights) << scene.source << " " << illumination;
  for (const char* counter :
       {"shading/lighting_evaluations", "shading/light_terms", "shading/normalisations",
        "shading/pow_calls", "shading/pixels_lit"}) {
    EXPECT_EQ(fast.counters.get(counter), readable.counters.get(counter))
        << counter << " " << illumination;
  }
}

const std::filesystem::path kScenes = std::filesystem::path(CGW_SOURCE_DIR) / "scenes";

TEST(ShadingFastPath, MatchesTheReadablePathWithinOneStepForEveryModelItKnows) {
  const Scene scene =
      load_scene(kScenes / "shading_spheres.json");  // point, spot and directional lights
  for (const char* model : {"lambert", "phong", "blinn"}) expect_same_frame(scene, model);
}

TEST(ShadingFastPath, LosesNothingFarFromTheOrigin) {
  Scene scene = load_scene(kScenes / "shading_spheres.json");
  const glm::dvec3 shift(1e6, -1e6, 1e6);
  for (Polygon& p : scene.polygons) {
    for (glm::dvec3& v : p.vertices) v += shift;
  }
  for (Light& l : scene.lights) l.position += shift;
  scene.camera.eye += shift, scene.camera.target += shift;
  expect_same_frame(scene, "blinn");
}

TEST(ShadingFastPath, KnowsEveryRegisteredIlluminationModel) {
  // A model added to the registry needs its specular term in phong_float.cpp too, or this fails.
  for (const std::string& name : IlluminationRegistry::instance().names())
    EXPECT_TRUE(float_path_supports(name)) << name;
}

}  // namespace
}  // namespace cgw
