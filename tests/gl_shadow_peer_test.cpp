// OpenGL's shadow map (gl-shadow-map) beside ours (shadow-zbuffer) at the same resolution and
// bias, a directional light's map and a point light's cube: the lit and shadowed pixels they agree
// on, and where they part, which of the two formulas of the slope bias is the reason.
#include "gl/gl_shadow_peer.h"

#include <gtest/gtest.h>

#include <filesystem>

#include "frame/render_frame.h"
#include "scene/scene_loader.h"
#include "visibility/visibility_algorithm.h"

namespace cgw {
namespace {

const std::filesystem::path kScenes = std::filesystem::path(CGW_SOURCE_DIR) / "scenes";

class GlShadowPeer : public ::testing::Test {
 protected:
  static void SetUpTestSuite() { gl::register_gl_shadow_peer(); }
};

Frame shadowed(const Scene& scene, const ScreenScene& screen, const std::string& shadow) {
  Recipe r;
  r.set(Stage::shading, "phong");
  r.set(Stage::shadow, shadow);
  return render_frame(scene, screen, r);
}

ShadowComparison between(const Frame& ours, const Frame& gl) {
  return compare_shadow_factors(ours.shadow, gl.shadow, ours.visibility.frame, gl.visibility.frame);
}

TEST_F(GlShadowPeer, OurShadowZBufferAndGlsAgreeOnLitAndShadowedPixels) {
  for (const char* name :
       {"shadow_cornell_box_30", "shadow_cornell_box_85", "shadow_grazing_light"}) {
    const Scene scene = load_scene(kScenes / (std::string(name) + ".json"));
    const ScreenScene screen = build_screen_scene(scene);
    for (const char* bias : {"", ":slope-bias=1", ":bias=0.1"}) {
      SCOPED_TRACE(std::string(name) + bias);
      const Frame ours =
          shadowed(scene, screen, std::string("shadow-zbuffer:resolution=512") + bias);
      const Frame gl = shadowed(scene, screen, std::string("gl-shadow-map:resolution=512") + bias);
      const ShadowComparison c = between(ours, gl);
      ASSERT_GT(c.compared, 10000u);
      const double differing = double(c.acne + c.aliasing + c.leaks) / double(c.compared);
      // The slope bias is the one place the formulas differ (GL: the larger of the x and y depth
      // slopes; ours: the whole gradient), most where the light grazes.
      EXPECT_LT(differing, std::string(bias) == ":slope-bias=1" ? 0.02 : 0.001);
    }
  }
}

TEST_F(GlShadowPeer, APointLightsCubeAgreesOnceTheSlopeIsBiased) {
  // At zero bias a perspective map's acne is decided below the depth buffer's step, where GL's
  // rounding and ours part (a property, not a test); with the slope bias the two agree.
  for (const char* name : {"shadow_thin_wall", "shadow_pole"}) {
    SCOPED_TRACE(name);
    const Scene scene = load_scene(kScenes / (std::string(name) + ".json"));
    const ScreenScene screen = build_screen_scene(scene);
    const Frame ours =
        shadowed(scene, screen, "shadow-zbuffer:resolution=512:slope-bias=1:depth-format=fixed24");
    const Frame gl = shadowed(scene, screen, "gl-shadow-map:resolution=512:slope-bias=1");
    EXPECT_EQ(gl.counters.get("shadow/maps"), 6.0);
    const ShadowComparison c = between(ours, gl);
    ASSERT_GT(c.compared, 10000u);
    EXPECT_LT(double(c.acne + c.aliasing + c.leaks) / double(c.compared), 0.001);
  }
}

TEST_F(GlShadowPeer, APointLightsConstantBiasIsAppliedByTheMaskShaderAsOursIs) {
  // Perspective maps: the bias moves the fragment's depth towards the light in the shader
  // (glPolygonOffset's units are window depth, not linear in distance there). Both biases
  // give the same lit and shadowed pixels as ours, and the bias does change the answer.
  for (const char* name : {"shadow_thin_wall", "shadow_pole"}) {
    SCOPED_TRACE(name);
    const Scene scene = load_scene(kScenes / (std::string(name) + ".json"));
    const ScreenScene screen = build_screen_scene(scene);
    for (const char* bias : {":bias=0.05", ":bias=0.3", ":bias=0.02:slope-bias=1"}) {
      SCOPED_TRACE(bias);
      const Frame ours = shadowed(
          scene, screen, std::string("shadow-zbuffer:resolution=512:depth-format=fixed24") + bias);
      const Frame gl = shadowed(scene, screen, std::string("gl-shadow-map:resolution=512") + bias);
      const ShadowComparison c = between(ours, gl);
      ASSERT_GT(c.compared, 10000u);
      EXPECT_LT(double(c.acne + c.aliasing + c.leaks) / double(c.compared), 0.001);
    }
    const Frame unbiased = shadowed(scene, screen, "gl-shadow-map:resolution=512");
    const Frame biased = shadowed(scene, screen, "gl-shadow-map:resolution=512:bias=0.3");
    const ShadowComparison moved = between(unbiased, biased);
    EXPECT_GT(moved.acne + moved.aliasing + moved.leaks, 0u) << "the bias changed nothing";
  }
}

}  // namespace
}  // namespace cgw
