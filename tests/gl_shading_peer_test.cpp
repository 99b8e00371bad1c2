// OpenGL's lighting (llvmpipe through OSMesa: fixed function and GLSL) against our shading
// methods, in the terms the bench reports (measure/image_error.h: both sRGB-encoded, the share of
// pixels within one 8-bit step). Both sides take their ids from the `gl` visibility peer, so they
// see the same polygon at every pixel and only the shading differs; one test lets our z-buffer
// decide visibility instead.
#include "gl/gl_shading_peer.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <string>
#include <vector>

#include "frame/render_frame.h"
#include "gl/gl_peer.h"
#include "measure/image_error.h"
#include "scene/scene_loader.h"
#include "visibility/visibility_algorithm.h"

namespace cgw {
namespace {

const std::filesystem::path kScenes = std::filesystem::path(CGW_SOURCE_DIR) / "tests/data/scenes";
constexpr double kAgreement = 0.999;  // of the pixels both cover, within one 8-bit step

void register_peers() {
  gl::register_gl_peer();
  gl::register_gl_shading_peer();
}

Frame shade(const Scene& scene, const std::string& shading, const std::string& illumination,
            const std::string& visibility = "gl") {
  register_peers();
  Recipe recipe;
  recipe.set(Stage::visibility, visibility);
  recipe.set(Stage::shading, shading);
  recipe.set(Stage::illumination, illumination);
  return render_frame(scene, build_screen_scene(scene), recipe);
}

// Over the pixels both frames cover.
ImageError agreement(const Frame& a, const Frame& b) {
  const std::vector<PolygonId>& ia = a.visibility.frame.ids;
  const std::vector<PolygonId>& ib = b.visibility.frame.ids;
  std::vector<std::uint8_t> mask(ia.size());
  for (std::size_t k = 0; k < mask.size(); ++k)
    mask[k] = ia[k] != kBackgroundId && ib[k] != kBackgroundId;
  return image_error(a.color(), b.color(), mask, a.width(), a.height());
}

std::size_t beyond_one_step(const ImageError& e) {
  return static_cast<std::size_t>(double(e.pixels) * (1.0 - e.within_one_step) + 0.5);
}

std::string describe(const ImageError& e) {
  return std::to_string(e.pixels) + " pixels, " + std::to_string(beyond_one_step(e)) +
         " beyond one step, max error " + std::to_string(e.max_error * 255.0) + " steps";
}

TEST(GlShadingPeer, RegistersThreeIndependentPeersOnceFromOutsideCore) {
  register_peers();
  register_peers();
  for (const char* name : {"gl-flat", "gl-gouraud", "gl-blinn-glsl"}) {
    const ShadingInfo& info = ShadingRegistry::instance().get(name);
    EXPECT_TRUE(info.independent_peer) << name;
    EXPECT_FALSE(info.is_reference) << name;
    EXPECT_FALSE(info.needs_surface) << name;  // GL interpolates for itself
  }
  for (const char* name : {"unlit", "flat", "gouraud", "phong", "exact"}) {
    EXPECT_FALSE(ShadingRegistry::instance().get(name).independent_peer) << name;
  }
}

TEST(GlShadingPeer, CoversExactlyThePixelsTheGlVisibilityPeerSees) {
  // The background is black and every material has an ambient term, so a lit pixel is never
  // the background: GL's shading pass and its visibility pass draw the same pixels.
  Scene scene = load_scene(kScenes / "gl_shading_lights.json");
  scene.image.background = glm::vec3(0.0f);
  for (const char* name : {"gl-flat", "gl-gouraud", "gl-blinn-glsl"}) {
    const Frame f = shade(scene, name, "blinn");
    std::size_t mismatched = 0, covered = 0;
    for (std::size_t k = 0; k < f.color().size(); ++k) {
      const bool seen = f.visibility.frame.ids[k] != kBackgroundId;
      covered += seen;
      mismatched += seen == (f.color()[k] == glm::vec3(0.0f));
    }
    EXPECT_GT(covered, 10000u) << name;
    EXPECT_EQ(mismatched, 0u) << name;
  }
}

TEST(GlShadingPeer, GlGouraudAgreesWithGouraudUnderAttenuatedPointAndSpotLights) {
  const Scene scene = load_scene(kScenes / "gl_shading_lights.json");
  const ImageError e =
      agreement(shade(scene, "gouraud", "blinn"), shade(scene, "gl-gouraud", "blinn"));
  RecordProperty("within_one_step", std::to_string(e.within_one_step));
  EXPECT_GT(e.pixels, 10000u);
  EXPECT_GE(e.within_one_step, kAgreement) << describe(e);
}

TEST(GlShadingPeer, GlGouraudAgreesWithGouraudOverOurOwnZBuffersPixels) {
  // GL draws every pixel itself whatever the recipe's visibility; here ours sees the scene
  // through our z-buffer, and the pixels both cover are compared.
  const Scene scene = load_scene(kScenes / "gl_shading_lights.json");
  const ImageError e = agreement(shade(scene, "gouraud", "blinn", "zbuffer"),
                                 shade(scene, "gl-gouraud", "blinn", "zbuffer"));
  EXPECT_GT(e.pixels, 10000u);
  EXPECT_GE(e.within_one_step, kAgreement) << describe(e);
}

TEST(GlShadingPeer, GlslBlinnAgreesWithPhongShadingPerPixel) {
  const Scene scene = load_scene(kScenes / "gl_shading_lights.json");
  const ImageError e =
      agreement(shade(scene, "phong", "blinn"), shade(scene, "gl-blinn-glsl", "blinn"));
  RecordProperty("within_one_step", std::to_string(e.within_one_step));
  EXPECT_GT(e.pixels, 10000u);
  EXPECT_GE(e.within_one_step, kAgreement) << describe(e);
}

TEST(GlShadingPeer, GlFlatAgreesWithFlatWhereTheLightDoesNotVaryOverAPolygon) {
  const Scene scene = load_scene(kScenes / "gl_shading_directional.json");
  const ImageError e =
      agreement(shade(scene, "flat", "lambert"), shade(scene, "gl-flat", "lambert"));
  RecordProperty("within_one_step", std::to_string(e.within_one_step));
  EXPECT_GT(e.pixels, 10000u);
  EXPECT_GE(e.within_one_step, kAgreement) << describe(e);
}

TEST(GlShadingPeer, GlFlatLightsTheLastVertexNotTheCentroidUnderPointLights) {
  // Point lights and a specular term vary over each polygon: GL's provoking vertex and our
  // centroid see different L and V.
  const Scene scene = load_scene(kScenes / "gl_shading_lights.json");
  const ImageError e = agreement(shade(scene, "flat", "blinn"), shade(scene, "gl-flat", "blinn"));
  EXPECT_LT(e.within_one_step, 0.9) << describe(e);
}

// Gouraud on a quad depends on its diagonal. GL is given the split the surface buffer uses, so
// both interpolate the same triangles: none of the 6,728 pixels the quads cover is more than one
// step apart. Split on the other diagonal, ours differs from GL's on 5,932 of them (by up to 20
// steps). The lights' Ip exceed 1: GL takes light colours unclamped, as we do.
TEST(GlShadingPeer, QuadsAreSplitOnTheSameDiagonalAsOurs) {
  const Scene scene = load_scene(kScenes / "gl_shading_quads.json");
  const Frame gl = shade(scene, "gl-gouraud", "blinn");
  const ImageError same = agreement(shade(scene, "gouraud", "blinn"), gl);
  EXPECT_NEAR(double(same.pixels), 6728.0, 20.0);
  EXPECT_EQ(beyond_one_step(same), 0u) << describe(same);

  Scene other = scene;  // each quad's vertex list starts one corner later: the other diagonal
  for (Polygon& p : other.polygons) {
    std::rotate(p.vertices.begin(), p.vertices.begin() + 1, p.vertices.end());
    std::rotate(p.normals.begin(), p.normals.begin() + 1, p.normals.end());
  }
  const ImageError split = agreement(shade(other, "gouraud", "blinn"), gl);
  EXPECT_NEAR(double(beyond_one_step(split)), 5932.0, 0.01 * double(split.pixels))
      << describe(split);
}

// The sRGB encoding (IEC 61966-2-1) in 8 bits, as the bench compares.
int srgb8(float linear) {
  const double c = std::clamp(double(linear), 0.0, 1.0);
  return int(
      std::lround(255.0 * (c <= 0.0031308 ? 12.92 * c : 1.055 * std::pow(c, 1.0 / 2.4) - 0.055)));
}

// An 8-bit linear buffer rounds by up to half of 1/255 in linear light, which the sRGB encoding
// stretches beyond one display step wherever its slope exceeds 2: below a linear 0.0745. That is
// why the peers read a 16-bit buffer by default; with 8 bits about one pixel in ten misses, all
// of them in dark channels.
TEST(GlShadingPeer, AnEightBitLinearBufferMissesOneStepOnlyInDarkTones) {
  const Scene scene = load_scene(kScenes / "gl_shading_lights.json");
  const Frame ours = shade(scene, "gouraud", "blinn");
  const Frame gl = shade(scene, "gl-gouraud:color-bits=8", "blinn");
  const ImageError e = agreement(ours, gl);
  RecordProperty("within_one_step", std::to_string(e.within_one_step));
  EXPECT_LT(e.within_one_step, 0.95) << describe(e);
  EXPECT_GT(e.within_one_step, 0.85) << describe(e);
  constexpr float kDark = 0.08f;  // 0.0745 plus the half step GL's value may lie away
  std::size_t bright_misses = 0;
  for (std::size_t k = 0; k < ours.color().size(); ++k) {
    if (gl.visibility.frame.ids[k] == kBackgroundId) continue;
    for (int ch = 0; ch < 3; ++ch) {
      const bool miss = std::abs(srgb8(ours.color()[k][ch]) - srgb8(gl.color()[k][ch])) > 1;
      bright_misses += miss && ours.color()[k][ch] >= kDark;
    }
  }
  EXPECT_EQ(bright_misses, 0u);
}

TEST(GlShadingPeer, AnOrthographicCameraLooksAlongZForGlAsForUs) {
  // No local viewer: V = +z in eye space, as toward_eye() gives for a parallel projection.
  Scene scene = load_scene(kScenes / "gl_shading_lights.json");
  scene.camera.projection = Projection::orthographic;
  scene.camera.ortho_height = 4.0;
  const ImageError g =
      agreement(shade(scene, "gouraud", "blinn"), shade(scene, "gl-gouraud", "blinn"));
  RecordProperty("gouraud_within_one_step", std::to_string(g.within_one_step));
  EXPECT_GE(g.within_one_step, kAgreement) << describe(g);
  const ImageError p =
      agreement(shade(scene, "phong", "blinn"), shade(scene, "gl-blinn-glsl", "blinn"));
  RecordProperty("phong_within_one_step", std::to_string(p.within_one_step));
  EXPECT_GE(p.within_one_step, kAgreement) << describe(p);
}

TEST(GlShadingPeer, RefusesTheModelsGlDoesNotEvaluate) {
  const Scene scene = load_scene(kScenes / "gl_shading_lights.json");
  EXPECT_THROW(shade(scene, "gl-blinn-glsl", "phong"), UsageError);
  EXPECT_THROW(shade(scene, "gl-blinn-glsl", "lambert"), UsageError);
  EXPECT_THROW(shade(scene, "gl-gouraud", "phong"), UsageError);
  EXPECT_NO_THROW(shade(scene, "gl-gouraud", "lambert"));  // drawn without the specular term
}

TEST(GlShadingPeer, FixedFunctionRefusesAShininessBeyondGlsRangeAndGlslTakesIt) {
  Scene scene = load_scene(kScenes / "gl_shading_lights.json");
  scene.materials[0].exponent = 200.0;  // GL_SHININESS lies in [0, 128]
  EXPECT_THROW(shade(scene, "gl-gouraud", "blinn"), AlgorithmError);
  const ImageError e =
      agreement(shade(scene, "phong", "blinn"), shade(scene, "gl-blinn-glsl", "blinn"));
  EXPECT_GE(e.within_one_step, kAgreement) << describe(e);
}

}  // namespace
}  // namespace cgw
