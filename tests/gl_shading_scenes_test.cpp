// The GL shading peers on every shipped scene that is lit (scenes/shading_*, shadow_*,
// transparency_*): where GL's equation is ours (shading_peer.cpp lists where it is not), Gouraud
// and per-pixel Blinn agree with llvmpipe within one 8-bit step on >= 99.9 % of the pixels both
// cover (measured 2026-12-18: 100 % on every one of them). A scene GL refuses must be refused for
// the reason the peer states (AlgorithmError).
#include <gtest/gtest.h>

#include <filesystem>

#include "frame/render_frame.h"
#include "gl/gl_peer.h"
#include "gl/gl_shading_peer.h"
#include "scene/scene_loader.h"
#include "visibility/visibility_algorithm.h"

namespace cgw {
namespace {

const std::filesystem::path kScenes = std::filesystem::path(CGW_SOURCE_DIR) / "scenes";

std::vector<std::filesystem::path> lit_scenes() {
  std::vector<std::filesystem::path> out;
  for (const auto& entry : std::filesystem::directory_iterator(kScenes)) {
    const std::string name = entry.path().filename().string();
    if (entry.path().extension() != ".json") continue;
    if (name.rfind("shading_", 0) == 0 || name.rfind("shadow_", 0) == 0 ||
        name.rfind("transparency_", 0) == 0) {
      out.push_back(entry.path());
    }
  }
  std::sort(out.begin(), out.end());
  return out;
}

Frame shade(const Scene& scene, const ScreenScene& screen, const std::string& shading) {
  Recipe r;
  r.set(Stage::visibility, "gl");
  r.set(Stage::shading, shading);
  return render_frame(scene, screen, r);
}

ImageError agreement(const Frame& a, const Frame& b) {
  std::vector<std::uint8_t> mask(a.visibility.frame.ids.size());
  for (std::size_t k = 0; k < mask.size(); ++k) {
    mask[k] =
        a.visibility.frame.ids[k] != kBackgroundId && b.visibility.frame.ids[k] != kBackgroundId;
  }
  return image_error(a.color(), b.color(), mask, a.width(), a.height());
}

// Quads and larger polygons are compared too: Gouraud depends on the diagonal, and GL's split is
// the same as ours (tested in gl_shading_peer_test.cpp).
TEST(GlShadingScenes, GouraudAndPerPixelBlinnAgreeWithLlvmpipeOnEveryLitScene) {
  gl::register_gl_peer();
  gl::register_gl_shading_peer();
  const auto scenes = lit_scenes();
  ASSERT_GE(scenes.size(), 15u);
  std::size_t compared = 0;
  for (const auto& path : scenes) {
    const std::string name = path.filename().string();
    SCOPED_TRACE(name);
    const Scene scene = load_scene(path);
    const ScreenScene screen = build_screen_scene(scene);
    try {
      const ImageError blinn =
          agreement(shade(scene, screen, "phong"), shade(scene, screen, "gl-blinn-glsl"));
      EXPECT_GT(blinn.pixels, 1000u);
      EXPECT_GE(blinn.within_one_step, 0.999) << "phong against gl-blinn-glsl";
      ++compared;
    } catch (const AlgorithmError& e) {
      // The GLSL peer's texel would replace Ka and Kd inside the equation (transparency_cutout).
      EXPECT_NE(std::string(e.what()).find("textured polygons are not drawn"), std::string::npos)
          << e.what();
    }
    try {
      const ImageError gouraud =
          agreement(shade(scene, screen, "gouraud"), shade(scene, screen, "gl-gouraud"));
      EXPECT_GE(gouraud.within_one_step, 0.999) << "gouraud against gl-gouraud";
      ++compared;
    } catch (const AlgorithmError& e) {
      // Fixed-function GL cannot draw it (shading_missed_highlight's n = 200): it says why.
      EXPECT_NE(std::string(e.what()).find("GL_SHININESS lies in [0, 128]"), std::string::npos)
          << e.what();
    }
  }
  EXPECT_GE(compared, 2 * scenes.size() - 2) << "every scene and peer but the two GL refuses";
}

}  // namespace
}  // namespace cgw
