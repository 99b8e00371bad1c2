// Our texture filters against OpenGL's (llvmpipe through OSMesa, filter hacks off) on the same
// scenes and texels: nearest, bilinear and the four mip-map modes must agree within one 8-bit
// step on at least 99.9% of the pixels both draw, under every wrap mode.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>

#include "gl/gl_texture_peer.h"
#include "scene/scene_loader.h"
#include "texture/texture_experiment.h"

namespace cgw {
namespace {

constexpr double kRequiredAgreement = 0.999;
const std::vector<std::string> kFilters = {"nearest",           "bilinear",           "nearest-mip-nearest",
                                           "linear-mip-nearest", "nearest-mip-linear", "trilinear"};

struct Agreement {
  std::size_t compared = 0, within_one_step = 0;
  double fraction() const { return compared ? double(within_one_step) / double(compared) : 0.0; }
};

Agreement compare_with_gl(const Scene& scene, const std::string& filter, const OptionValues& given = {}) {
  const TextureExperiment e = run_texture_experiment(scene, {}, 1, 1);
  const TextureFilterInfo& info = TextureFilterRegistry::instance().get(filter);
  const OptionValues options = resolve_options(info.name, info.options, given);
  const TexturedFrame ours = render_textured(scene, e.screen, e.visible, e.textures, {filter, options});
  const gl::GlTexturedImage theirs = gl::draw_textured_gl(scene, e.screen, e.textures, filter, options);
  Agreement a;
  for (std::size_t k = 0; k < ours.color.size(); ++k) {
    if (!ours.textured[k] || !theirs.covered[k]) continue;
    ++a.compared;
    bool close = true;
    for (int ch = 0; ch < 3; ++ch) {
      const long q = std::lround(255.0 * std::clamp(double(ours.color[k][ch]), 0.0, 1.0));
      close = close && std::abs(q - long(theirs.rgb[k][ch])) <= 1;
    }
    a.within_one_step += close ? 1 : 0;
  }
  return a;
}

Scene shipped(const std::string& name) {
  return load_scene(std::filesystem::path(CGW_SOURCE_DIR) / "scenes" / name);
}

// A tilted NPOT grid with uvs from -1.3 to 2.4, so every wrap mode is exercised at every level.
Scene wrap_scene(const std::string& wrap) {
  const std::string json = R"({"image": {"width": 160, "height": 120},
    "camera": {"eye": [0, 1.2, 2.5], "target": [0, 0, -1], "fovy": 60},
    "textures": [{"name": "g", "procedural": "checker", "size": [37, 23], "cells": 5, "wrap": ")" + wrap +
                           R"(", "border": [0.2, 0.9, 0.4], "color_a": [0.9, 0.3, 0.1], "color_b": [0.1, 0.2, 0.8]}],
    "polygons": [{"vertices": [[-2, 0, 1.5], [2, 0, 1.5], [2, 0, -6], [-2, 0, -6]],
                  "uvs": [[-1.3, 2.4], [2.4, 2.4], [2.4, -1.3], [-1.3, -1.3]], "texture": "g"}]})";
  return parse_scene(json, "wrap_" + wrap, ".");
}

TEST(GlTexture, FiltersMatchOpenGLOnTheShippedScenes) {
  for (const char* file : {"texture_checker_horizon.json", "texture_zone_plate.json", "texture_text_page.json",
                           "texture_mip_levels.json"}) {
    for (const std::string& filter : kFilters) {
      const Agreement a = compare_with_gl(shipped(file), filter);
      EXPECT_GT(a.compared, 10000u) << file << " " << filter;
      EXPECT_GE(a.fraction(), kRequiredAgreement) << file << " " << filter << ": " << a.within_one_step << " of "
                                                  << a.compared;
    }
  }
}

TEST(GlTexture, EveryWrapModeMatchesOpenGLForNearestLinearAndMipModes) {
  for (const char* wrap : {"repeat", "mirrored_repeat", "clamp_to_edge", "clamp_to_border"}) {
    for (const std::string& filter : kFilters) {
      const Agreement a = compare_with_gl(wrap_scene(wrap), filter);
      EXPECT_GT(a.compared, 5000u) << wrap << " " << filter;
      EXPECT_GE(a.fraction(), kRequiredAgreement) << wrap << " " << filter << ": " << a.within_one_step << " of "
                                                  << a.compared;
    }
  }
}

TEST(GlTexture, LodBiasAndClampsMatchOpenGL) {
  const Scene scene = shipped("texture_mip_levels.json");
  for (const OptionValues& o : std::vector<OptionValues>{{{"lod-bias", "1.5"}}, {{"min-lod", "2"}},
                                                         {{"max-lod", "1.25"}}, {{"lod-bias", "-0.75"}}}) {
    const Agreement a = compare_with_gl(scene, "trilinear", o);
    EXPECT_GE(a.fraction(), kRequiredAgreement) << o.begin()->first << "=" << o.begin()->second;
  }
}

}  // namespace
}  // namespace cgw
