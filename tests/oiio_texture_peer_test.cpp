// OpenImageIO's TextureSystem as the texture bench's peer: fed our texels and our footprints, its
// closest and bilinear lookups without MIP-maps must give our nearest and bilinear within one
// 8-bit step, under the wrap modes it has; what it cannot do is refused with a message.
#include "peers/oiio_texture_peer.h"

#include <gtest/gtest.h>

#include <filesystem>

#include "scene/scene_loader.h"
#include "texture/texture_experiment.h"
#include "texture/texture_source.h"

namespace cgw {
namespace {

constexpr double kRequiredAgreement = 0.999;

// A tilted NPOT checker with uvs from -1.3 to 2.4: magnified near the eye, minified far away,
// every wrap mode reached.
Scene small_floor(const std::string& wrap, const std::string& border = "[0, 0, 0]") {
  const std::string json = R"({"image": {"width": 96, "height": 72},
    "camera": {"eye": [0, 1.2, 2.5], "target": [0, 0, -1], "fovy": 60},
    "textures": [{"name": "g", "procedural": "checker", "size": [37, 23], "cells": 5, "wrap": ")" +
                           wrap + R"(", "border": )" + border +
                           R"(, "color_a": [0.9, 0.3, 0.1], "color_b": [0.1, 0.2, 0.8]}],
    "polygons": [{"vertices": [[-2, 0, 1.5], [2, 0, 1.5], [2, 0, -6], [-2, 0, -6]],
                  "uvs": [[-1.3, 2.4], [2.4, 2.4], [2.4, -1.3], [-1.3, -1.3]], "texture": "g"}]})";
  return parse_scene(json, "oiio_" + wrap, ".");
}

std::filesystem::path temp_dir() {
  return std::filesystem::temp_directory_path() /
         ("cgw_oiio_" +
          std::string(::testing::UnitTest::GetInstance()->current_test_info()->name()));
}

TEST(OiioTexturePeer, ClosestAndBilinearMatchOurNearestAndBilinearWithinOneStep) {
  for (const char* wrap : {"repeat", "mirrored_repeat", "clamp_to_edge", "clamp_to_border"}) {
    const Scene scene = small_floor(wrap);
    const TextureExperiment e =
        run_texture_experiment(scene, parse_texture_choices("nearest,bilinear"), 1, 1);
    const std::filesystem::path dir = temp_dir();
    {
      const peers::OiioTexturePeer peer(e.textures, dir);
      for (const TextureResult& ours : e.results) {
        const TexturedFrame theirs =
            peer.render(scene, e.screen, e.visible, ours.choice.filter, {}, 2);
        const ImageError d = image_error(theirs.color, ours.frame.color, ours.frame.textured,
                                         theirs.width, theirs.height);
        std::printf("oiio %-16s %-8s: %.5f within one step, max %.4f (%zu px)\n", wrap,
                    ours.choice.filter.c_str(), d.within_one_step, d.max_error, d.pixels);
        EXPECT_GT(d.pixels, 2000u) << wrap;
        EXPECT_GE(d.within_one_step, kRequiredAgreement) << wrap << " " << ours.choice.filter;
        EXPECT_EQ(theirs.counters.get("texture/samples"),
                  ours.frame.counters.get("texture/samples"));
      }
    }
    std::filesystem::remove_all(dir);
  }
}

TEST(OiioTexturePeer, RefusesABorderColourItCannotDo) {
  const Scene scene = small_floor("clamp_to_border", "[1, 1, 1]");
  const std::vector<Texture> textures = make_scene_textures(scene);
  EXPECT_THROW(peers::OiioTexturePeer(textures, temp_dir()), std::runtime_error);
  std::filesystem::remove_all(temp_dir());
}

TEST(OiioTexturePeer, EveryRegisteredFilterHasAModeAndOnlyRipmapSatAndEwaAStandIn) {
  for (const std::string& name : TextureFilterRegistry::instance().names()) {
    const auto mode = peers::oiio_mode(name);
    ASSERT_TRUE(mode.has_value()) << name;
    EXPECT_EQ(mode->matching, name != "ripmap" && name != "sat" && name != "ewa") << name;
  }
  EXPECT_FALSE(peers::oiio_mode("bicubic").has_value());
}

}  // namespace
}  // namespace cgw
