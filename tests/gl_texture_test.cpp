// Our texture filters against OpenGL's (llvmpipe through OSMesa, filter hacks off) on the same
// scenes and texels: nearest, bilinear and the four mip-map modes must agree within one 8-bit
// step on at least 99.9% of the pixels both draw, under every wrap mode.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <map>

#include "gl/gl_texture_peer.h"
#include "gl/gl_texture_timing.h"
#include "scene/scene_loader.h"
#include "texture/texture_experiment.h"

namespace cgw {
namespace {

constexpr double kRequiredAgreement = 0.999;

struct Agreement {
  std::size_t compared = 0, within_one_step = 0, within_two_steps = 0;
  double fraction() const { return compared ? double(within_one_step) / double(compared) : 0.0; }
  double fraction2() const { return compared ? double(within_two_steps) / double(compared) : 0.0; }
};

// How our mip modes are set up to do what llvmpipe does where the spec lets it choose: LOD from
// 2x2-quad differences, its piecewise-linear log2, and no c = 1/2 magnification switch.
constexpr bool kAsLlvmpipe = true;

Agreement compare_with_gl(const Scene& scene, const std::string& filter, OptionValues given = {},
                          bool as_llvmpipe = kAsLlvmpipe) {
  const TextureExperiment e = run_texture_experiment(scene, {}, 1, 1);
  const TextureFilterInfo& info = TextureFilterRegistry::instance().get(filter);
  const bool mipmapped = filter != "nearest" && filter != "bilinear";
  if (as_llvmpipe && mipmapped) {
    given["lod-log2"] = "llvmpipe";
    given["mag-switch"] = "zero";
  }
  const OptionValues options = resolve_options(info.name, info.options, given);
  const Derivatives d = as_llvmpipe && mipmapped ? Derivatives::quad_coarse : Derivatives::analytic;
  const TexturedFrame ours =
      render_textured(scene, e.screen, e.visible, e.textures, {filter, options, "", d});
  const gl::GlTexturedImage theirs =
      gl::draw_textured_gl(scene, e.screen, e.textures, filter, options);
  Agreement a;
  for (std::size_t k = 0; k < ours.color.size(); ++k) {
    if (!ours.textured[k] || !theirs.covered[k]) continue;
    ++a.compared;
    long worst = 0;
    for (int ch = 0; ch < 3; ++ch) {
      const long q = std::lround(255.0 * std::clamp(double(ours.color[k][ch]), 0.0, 1.0));
      worst = std::max(worst, std::abs(q - long(theirs.rgb[k][ch])));
    }
    a.within_one_step += worst <= 1 ? 1 : 0;
    a.within_two_steps += worst <= 2 ? 1 : 0;
  }
  std::printf("gl agreement %-32s %-20s %s: %.5f within 1 step, %.5f within 2 (%zu px)\n",
              scene.source.c_str(), filter.c_str(),
              as_llvmpipe && mipmapped ? "as-llvmpipe" : "spec", a.fraction(), a.fraction2(),
              a.compared);
  return a;
}

Scene shipped(const std::string& name) {
  return load_scene(std::filesystem::path(CGW_SOURCE_DIR) / "scenes" / name);
}

// A tilted NPOT grid with uvs from -1.3 to 2.4, so every wrap mode is exercised at every level.
Scene wrap_scene(const std::string& wrap, int height = 120) {
  const std::string json =
      R"({"image": {"width": 160, "height": )" + std::to_string(height) + R"(},
    "camera": {"eye": [0, 1.2, 2.5], "target": [0, 0, -1], "fovy": 60},
    "textures": [{"name": "g", "procedural": "checker", "size": [37, 23], "cells": 5, "wrap": ")" +
      wrap +
      R"(", "border": [0.2, 0.9, 0.4], "color_a": [0.9, 0.3, 0.1], "color_b": [0.1, 0.2, 0.8]}],
    "polygons": [{"vertices": [[-2, 0, 1.5], [2, 0, 1.5], [2, 0, -6], [-2, 0, -6]],
                  "uvs": [[-1.3, 2.4], [2.4, 2.4], [2.4, -1.3], [-1.3, -1.3]], "texture": "g"}]})";
  return parse_scene(json, "wrap_" + wrap + "_" + std::to_string(height), ".");
}

TEST(GlTexture, NearestAndBilinearMatchOpenGLOnTheShippedScenesAndEveryWrapMode) {
  std::vector<Scene> scenes;
  for (const char* file :
       {"texture_checker_horizon.json", "texture_zone_plate.json", "texture_text_page.json"}) {
    scenes.push_back(shipped(file));
  }
  for (const char* wrap : {"repeat", "mirrored_repeat", "clamp_to_edge", "clamp_to_border"}) {
    scenes.push_back(wrap_scene(wrap));
  }
  for (const Scene& scene : scenes) {
    for (const std::string filter : {"nearest", "bilinear"}) {
      const Agreement a = compare_with_gl(scene, filter);
      EXPECT_GT(a.compared, 5000u) << scene.source << " " << filter;
      EXPECT_GE(a.fraction(), kRequiredAgreement) << scene.source << " " << filter;
    }
  }
}

TEST(GlTexture, MipModesMatchOpenGLWhereItsApproximationsAreFollowed) {
  std::vector<Scene> scenes;
  for (const char* file : {"texture_checker_horizon.json", "texture_zone_plate.json",
                           "texture_text_page.json", "texture_mip_levels.json"}) {
    scenes.push_back(shipped(file));
  }
  // The close-up floors put lambda near 0, where the levels blend with a small weight that any
  // difference in the quads' derivatives shows; odd heights pin that quads pair rows from the
  // image's bottom, as GL's window coordinates count them (textured_render.h).
  for (const char* wrap : {"repeat", "mirrored_repeat", "clamp_to_edge", "clamp_to_border"}) {
    scenes.push_back(wrap_scene(wrap));
  }
  for (int odd_height : {119, 121}) scenes.push_back(wrap_scene("mirrored_repeat", odd_height));
  for (const Scene& scene : scenes) {
    for (const std::string filter :
         {"nearest-mip-nearest", "linear-mip-nearest", "nearest-mip-linear", "trilinear"}) {
      const Agreement a = compare_with_gl(scene, filter);
      EXPECT_GT(a.compared, 5000u) << scene.source << " " << filter;
      EXPECT_GE(a.fraction(), kRequiredAgreement) << scene.source << " " << filter;
    }
  }
}

TEST(GlTexture, LodBiasAndClampsMatchOpenGLOnTheColourCodedLevels) {
  const Scene scene = shipped("texture_mip_levels.json");
  for (const OptionValues& o : std::vector<OptionValues>{{{"lod-bias", "1.5"}},
                                                         {{"min-lod", "2"}},
                                                         {{"max-lod", "1.25"}},
                                                         {{"lod-bias", "-0.75"}}}) {
    for (const std::string filter : {"nearest-mip-nearest", "trilinear"}) {
      const Agreement a = compare_with_gl(scene, filter, o);
      EXPECT_GE(a.fraction(), kRequiredAgreement)
          << filter << " " << o.begin()->first << "=" << o.begin()->second;
    }
  }
}

TEST(GlTexture, OurSpecLodDiffersFromLlvmpipesApproximationMeasurably) {
  // The spec's exact lambda and llvmpipe's differ by up to 0.043 levels: on the colour-coded
  // levels that is visible, which is why the checks above follow llvmpipe's choices.
  const Agreement spec =
      compare_with_gl(shipped("texture_mip_levels.json"), "trilinear", {}, false);
  EXPECT_LT(spec.fraction(), 0.9);
}

// The timed draw of the bench's scale section: an sRGB8 framebuffer read back as it is stored,
// and on every n-th row only when asked.
TEST(GlTexture, TimedDrawInTheSrgbFramebufferMatchesOurBilinearWithinOneStep) {
  const Scene scene = shipped("texture_checker_horizon.json");
  const TextureExperiment e =
      run_texture_experiment(scene, parse_texture_choices("bilinear"), 1, 1);
  int between = 0;  // the scale bench times its other renderers there, one frame after each of GL's
  const gl::GlTexturedTiming t =
      gl::time_textured_gl(scene, e.screen, e.textures, "bilinear", {}, {2, 1}, [&] { ++between; });
  ASSERT_EQ(t.frame_ms.size(), 2u);
  EXPECT_EQ(between, 2);
  const TexturedFrame& ours = e.results[0].frame;
  std::vector<std::uint8_t> both(t.covered.size());
  for (std::size_t k = 0; k < both.size(); ++k) both[k] = t.covered[k] && ours.textured[k];
  const ImageError d = image_error(t.linear, ours.color, both, t.width, t.height);
  std::printf("gl timed bilinear (sRGB8): %.5f within one step (%zu px)\n", d.within_one_step,
              d.pixels);
  EXPECT_GT(d.pixels, 30000u);
  EXPECT_GE(d.within_one_step, kRequiredAgreement);
  EXPECT_EQ(t.samples, static_cast<std::uint64_t>(ours.counters.get("texture/samples")));
}

TEST(GlTexture, TimedDrawOnEveryFourthRowDrawsThoseRowsAsTheWholeFrameDoes) {
  const Scene scene = shipped("texture_checker_horizon.json");
  const TextureExperiment e = run_texture_experiment(scene, {}, 1, 1);
  const TextureFilterInfo& info = TextureFilterRegistry::instance().get("trilinear");
  const OptionValues options = resolve_options(info.name, info.options, {});
  const gl::GlTexturedTiming whole =
      gl::time_textured_gl(scene, e.screen, e.textures, "trilinear", options, {1, 1});
  const gl::GlTexturedTiming rows =
      gl::time_textured_gl(scene, e.screen, e.textures, "trilinear", options, {1, 4});
  std::uint64_t expected = 0;
  for (int j = 0; j < rows.height; ++j) {
    EXPECT_EQ(rows.row_drawn[std::size_t(j)], j % 4 == 2 ? 1 : 0) << j;
    for (int i = 0; i < rows.width; ++i) {
      const std::size_t k = std::size_t(j) * std::size_t(rows.width) + std::size_t(i);
      if (j % 4 != 2) {
        EXPECT_EQ(rows.covered[k], 0) << i << "," << j;
        continue;
      }
      expected += whole.covered[k];
      EXPECT_EQ(rows.covered[k], whole.covered[k]) << i << "," << j;
      EXPECT_EQ(rows.linear[k], whole.linear[k]) << i << "," << j;
    }
  }
  EXPECT_EQ(rows.samples, expected);
  EXPECT_GT(expected, 5000u);
}

// GL's anisotropic filter is its own footprint assembly: not owed to match ours pixel for pixel,
// but measured against the same truth, and it must beat GL's own trilinear there as ours does.
// Drawn into an sRGB8 framebuffer object (gl_texture_timing.h), as the scale bench does: into
// OSMesa's own buffer llvmpipe's anisotropic path took about 4 minutes for this 320x240 frame,
// into the FBO a few seconds.
double gl_rmse_against_truth(const TextureExperiment& e, const Scene& scene,
                             const std::string& filter) {
  const TextureFilterInfo& info = TextureFilterRegistry::instance().get(filter);
  const OptionValues options = resolve_options(info.name, info.options, {});
  const gl::GlTexturedTiming theirs =
      gl::time_textured_gl(scene, e.screen, e.textures, filter, options, {1, 1});
  std::vector<std::uint8_t> mask(theirs.linear.size());
  for (std::size_t k = 0; k < mask.size(); ++k) mask[k] = e.truth.textured[k] && theirs.covered[k];
  return image_error(theirs.linear, e.truth.color, mask, e.truth.width, e.truth.height).rmse;
}

TEST(GlTexture, OpenGLsAnisotropicFilterBeatsItsTrilinearAgainstOurTruth) {
  const Scene scene = shipped("texture_checker_horizon.json");
  const TextureExperiment e =
      run_texture_experiment(scene, parse_texture_choices("trilinear,aniso"), 8, 1);
  const double gl_trilinear = gl_rmse_against_truth(e, scene, "trilinear");
  const double gl_aniso = gl_rmse_against_truth(e, scene, "aniso");
  std::printf(
      "horizon RMSE vs truth: ours trilinear %.4f aniso %.4f; llvmpipe trilinear %.4f aniso %.4f\n",
      e.results[0].error.rmse, e.results[1].error.rmse, gl_trilinear, gl_aniso);
  EXPECT_LT(gl_aniso, gl_trilinear);
  EXPECT_NEAR(gl_trilinear, e.results[0].error.rmse, 0.01);  // the same filter, up to LOD details
  EXPECT_LE(e.results[1].error.rmse, gl_aniso);  // ours is no worse (the bench's aniso target)
}

}  // namespace
}  // namespace cgw
