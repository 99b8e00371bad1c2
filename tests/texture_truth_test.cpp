// The checker's closed-form truth against oracles that do not share its code: a separable area
// count on an axis-aligned view, and dense supersampling of the same squares (nearest
// reconstruction), which must approach it as the sampling rate grows.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <filesystem>

#include "scene/scene_loader.h"
#include "test_scenes.h"
#include "texture/checker_closed_form.h"
#include "texture/texture_experiment.h"

namespace cgw {
namespace {

// The length of [a, b] on even squares of `square` texels (square k covers [k s, (k + 1) s)).
double even_length(double a, double b, double square) {
  double even = 0;
  for (double k = std::floor(a / square); k * square < b; ++k) {
    const double lo = std::max(a, k * square), hi = std::min(b, (k + 1) * square);
    if (hi > lo && std::fmod(k, 2.0) == 0) even += hi - lo;
  }
  return even;
}

TEST(TextureTruth, ClosedFormMatchesTheSeparableAreaOfAnAxisAlignedView) {
  constexpr int kSize = 64, kCells = 16, kPixels = 20;
  constexpr double kSquare = static_cast<double>(kSize) / kCells;
  constexpr double kRatio = 1.7, kOffset = 0.3;  // texels per pixel, texel offset of pixel 0
  Scene scene = test::pixel_scene(kPixels, kPixels);
  test::add_checker_window(scene, kPixels, kSize, kCells, kRatio, kOffset);
  scene.textures.back().color_a = glm::vec3(0.9f);
  scene.textures.back().color_b = glm::vec3(0.1f);
  const TextureExperiment e = prepare_texture_experiment(scene, 1);
  EXPECT_EQ(e.closed_form_pixels, static_cast<std::size_t>(kPixels * kPixels));
  EXPECT_EQ(e.truth_label(), "closed-form checker");
  double worst = 0;
  for (int j = 0; j < kPixels; ++j) {
    for (int i = 0; i < kPixels; ++i) {
      const double x0 = kOffset + i * kRatio, y0 = kOffset + j * kRatio;
      const double ex = even_length(x0, x0 + kRatio, kSquare),
                   ey = even_length(y0, y0 + kRatio, kSquare);
      // color_a where both or neither square index is even.
      const double share_a = (ex * ey + (kRatio - ex) * (kRatio - ey)) / (kRatio * kRatio);
      const double expected = 0.1 + 0.8 * share_a;
      worst = std::max(worst, std::abs(e.truth.color[e.truth.index(i, j)].g - expected));
    }
  }
  EXPECT_LT(worst, 1e-6);
}

TEST(TextureTruth, CheckerClosedFormAndSupersamplingAgreeWithinABoundThatShrinksWithTheRate) {
  const Scene scene =
      load_scene(std::filesystem::path(CGW_SOURCE_DIR) / "scenes/texture_checker_horizon.json");
  const TextureExperiment e = prepare_texture_experiment(scene, 16);
  const std::size_t textured = static_cast<std::size_t>(
      std::count(e.truth.textured.begin(), e.truth.textured.end(), std::uint8_t{1}));
  EXPECT_EQ(e.closed_form_pixels, textured);  // the whole floor, horizon rows included
  // Supersampling the same squares (nearest reconstruction) approaches the closed form: the
  // measured sRGB RMSE is 0.062, 0.028, 0.014, 0.0079 at 4, 8, 16, 32 sub-samples per axis.
  double previous = 1;
  for (int n : {4, 8, 16, 32}) {
    TruthOptions o{n};
    o.reconstruction = TruthReconstruction::nearest;
    const TexturedFrame s = supersampled_truth(scene, e.screen, e.visible, e.textures, o);
    const double rmse =
        image_error(s.color, e.closed_form.color, e.closed_form.textured, s.width, s.height).rmse;
    EXPECT_LT(rmse, 0.3 / n) << n;
    EXPECT_LT(rmse, previous) << n;
    previous = rmse;
  }
  // The supersampled truth reads the texels through bilinear reconstruction, which blurs the
  // squares' edges where they are magnified: at 16 x 16 it is 0.038 away, at 64 x 64 still 0.036.
  EXPECT_GT(e.supersampled_vs_closed_form.rmse, 0.03);
}

TEST(TextureTruth, TheClosedFormCoversOnlyRepeatedCheckers) {
  const auto label_of = [](const char* file) {
    const Scene scene = load_scene(std::filesystem::path(CGW_SOURCE_DIR) / "scenes" / file);
    return prepare_texture_experiment(scene, 2).truth_label();
  };
  EXPECT_EQ(label_of("texture_text_page.json"), "supersampled 2x2");
  const std::string mixed =
      label_of("texture_mesh.json");  // a checker floor beside a grid and text
  EXPECT_NE(mixed.find("closed-form checker on "), std::string::npos) << mixed;
  EXPECT_NE(mixed.find(", supersampled 2x2 elsewhere"), std::string::npos) << mixed;
}

}  // namespace
}  // namespace cgw
