// The frame pipeline textures from the surface buffer: each pixel's footprint as the buffer
// interpolated it. Perspective-correct, that is the texture stage's own closed form, so the
// texels are those of render_textured() on the visibility frame, to the bit; screen-affine, uv
// is linear in window space across each triangle, and the texture shows the course's
// perspective distortion.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>

#include "frame/render_frame.h"
#include "scene/scene_loader.h"
#include "texture/texture_source.h"
#include "texture/textured_render.h"

namespace cgw {
namespace {

const std::filesystem::path kScenes = std::filesystem::path(CGW_SOURCE_DIR) / "scenes";

Frame textured_frame(const Scene& scene, const ScreenScene& screen, const std::string& filter,
                     const std::string& interpolation = "perspective") {
  Recipe r;
  r.set(Stage::filter, filter);
  r.set(Stage::interpolation, interpolation);
  return render_frame(scene, screen, r);
}

TEST(FrameTexturing, PerspectiveFootprintsFromTheSurfaceBufferAreTheTextureStagesToTheBit) {
  for (const char* name : {"texture_checker_horizon", "texture_mesh", "texture_text_page"}) {
    SCOPED_TRACE(name);
    const Scene scene = load_scene(kScenes / (std::string(name) + ".json"));
    const ScreenScene screen = build_screen_scene(scene);
    const std::vector<Texture> textures = make_scene_textures(scene);
    for (const char* filter : {"nearest", "trilinear", "aniso", "ewa"}) {
      SCOPED_TRACE(filter);
      const Frame f = textured_frame(scene, screen, filter);
      ASSERT_TRUE(f.textured.has_value());
      FilterChoice choice;
      choice.filter = filter;
      const TexturedFrame direct =
          render_textured(scene, screen, f.visibility.frame, textures, choice);
      EXPECT_EQ(f.textured->textured, direct.textured);
      EXPECT_EQ(f.textured->color, direct.color);
      EXPECT_EQ(f.textured->fetches, direct.fetches);
      EXPECT_EQ(f.textured->lod, direct.lod);
    }
  }
}

// Along a row, inside one triangle, screen-affine uv has no second difference; a perspective
// one does where the plane recedes.
TEST(FrameTexturing, ScreenInterpolationMakesUvAffineInWindowSpaceAndWarpsTheTexture) {
  const Scene scene = load_scene(kScenes / "texture_checker_roll45.json");
  const ScreenScene screen = build_screen_scene(scene);
  const Frame perspective = textured_frame(scene, screen, "bilinear");
  const Frame affine = textured_frame(scene, screen, "bilinear", "screen");
  const auto largest_second_difference = [](const SurfaceBuffer& b) {
    double largest = 0.0;
    std::size_t triples = 0;
    const std::size_t w = std::size_t(b.width);
    for (int j = 1; j + 1 < b.height; ++j) {
      for (int i = 1; i + 1 < b.width; ++i) {
        const std::size_t k = std::size_t(j) * w + std::size_t(i);
        for (const std::size_t step : {std::size_t(1), w}) {  // along the row, down the column
          const std::size_t a = k - step, c = k + step;
          if (!b.has_footprint(a) || !b.has_footprint(k) || !b.has_footprint(c)) continue;
          if (b.ids[a] != b.ids[k] || b.ids[c] != b.ids[k]) continue;
          if (b.triangle[a] != b.triangle[k] || b.triangle[c] != b.triangle[k]) continue;
          for (const std::vector<double>* f : {&b.u, &b.v}) {
            largest = std::max(largest, std::abs((*f)[a] - 2.0 * (*f)[k] + (*f)[c]));
          }
          ++triples;
        }
      }
    }
    EXPECT_GT(triples, 10000u);
    return largest;
  };
  EXPECT_LT(largest_second_difference(affine.surface), 1e-9);
  EXPECT_GT(largest_second_difference(perspective.surface), 1e-6);
  // The texture follows: the checker's squares bend, most pixels change.
  ASSERT_TRUE(perspective.textured && affine.textured);
  std::size_t changed = 0, textured = 0;
  for (std::size_t k = 0; k < perspective.textured->color.size(); ++k) {
    if (!perspective.textured->textured[k]) continue;
    ++textured;
    const glm::vec3 d = perspective.textured->color[k] - affine.textured->color[k];
    if (std::max({std::abs(d.x), std::abs(d.y), std::abs(d.z)}) > 1.0f / 255.0f) ++changed;
  }
  EXPECT_GT(changed, textured / 10) << changed << " of " << textured;
}

}  // namespace
}  // namespace cgw
