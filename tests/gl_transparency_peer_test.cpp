// OpenGL's blending (gl-blinn-glsl:blend=...) beside the transparency stage's depth-sorted order:
// the same polygons far to near by their farthest depth, blended by the notes' formulas, GL's
// per-pixel Blinn lighting against phong's.
#include <gtest/gtest.h>

#include <filesystem>

#include "frame/render_frame.h"
#include "gl/gl_shading_peer.h"
#include "scene/scene_loader.h"

namespace cgw {
namespace {

const std::filesystem::path kScenes = std::filesystem::path(CGW_SOURCE_DIR) / "scenes";

class GlTransparencyPeer : public ::testing::Test {
 protected:
  static void SetUpTestSuite() { gl::register_gl_shading_peer(); }
};

Frame frame(const Scene& scene, const ScreenScene& screen, const std::string& shading,
            const std::string& transparency) {
  Recipe r;
  r.set(Stage::shading, shading);
  r.set(Stage::transparency, transparency);
  return render_frame(scene, screen, r);
}

TEST_F(GlTransparencyPeer, GlsBlendingInDepthOrderIsOursWithinOneStep) {
  for (const char* name :
       {"transparency_glass_panes", "transparency_interpenetration", "transparency_many_layers"}) {
    const Scene scene = load_scene(kScenes / (std::string(name) + ".json"));
    const ScreenScene screen = build_screen_scene(scene);
    for (const char* model : {"interpolated", "filtered"}) {
      SCOPED_TRACE(std::string(name) + " " + model);
      // GL's colour buffer clamps every blend to [0, 1]; ours with clamp=each does the same.
      const Frame ours =
          frame(scene, screen, "phong", std::string(model) + ":order=depth-sorted:clamp=each");
      const Frame gl = frame(scene, screen, std::string("gl-blinn-glsl:blend=") + model, "opaque");
      const FrameComparison c = compare_frames(gl, ours);
      EXPECT_GE(c.error.within_one_step, 0.999);
      // Composited in float and clamped once, the overexposed layers differ: a property, measured.
      const Frame unclamped =
          frame(scene, screen, "phong", std::string(model) + ":order=depth-sorted");
      const FrameComparison u = compare_frames(gl, unclamped);
      if (std::string(name) == "transparency_glass_panes") {
        EXPECT_LT(u.error.within_one_step, 0.95);
      }
    }
  }
}

}  // namespace
}  // namespace cgw
