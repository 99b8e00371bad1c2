// Texture filtering's explicit limits: footprints far outside [0, 1] or far larger than the
// texture cost bounded work in every filter and every wrap mode, and the closed-form truth keeps
// to its square budget and says when it ran out.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>

#include "scene/scene_loader.h"
#include "texture/checker_closed_form.h"
#include "texture/registry.h"
#include "texture/texture_source.h"
#include "visibility/registry.h"
#include "visibility/run.h"

namespace cgw {
namespace {

const std::filesystem::path kScenes = std::filesystem::path(CGW_SOURCE_DIR) / "scenes";

Texture checker(WrapMode wrap) {
  TextureDesc d;
  d.procedural = ProceduralKind::checker;
  d.width = d.height = 64;
  d.sampling.wrap_s = d.sampling.wrap_t = wrap;
  d.sampling.border = glm::vec4(0.25f, 0.5f, 0.75f, 1.0f);
  return make_texture(d, "test");
}

// A footprint of a uv range of 1e9 at uv 1e12 once took ewa's coarsest-level scan minutes.
TEST(TextureLimits, EveryFilterAnswersHugeFootprintsInBoundedWork) {
  constexpr std::uint64_t kMaxFetches = 100'000;  // per sample, any filter, any footprint
  for (const WrapMode wrap : {WrapMode::repeat, WrapMode::mirrored_repeat, WrapMode::clamp_to_edge,
                              WrapMode::clamp_to_border}) {
    const Texture t = checker(wrap);
    for (const TextureFilterInfo& info : TextureFilterRegistry::instance().all()) {
      const auto filter = info.create(resolve_options(info.name, info.options, {}), t);
      for (const double at : {0.5, 1e9, -1e12, 2147483648.0, -1e300}) {
        for (const double reach : {1e-6, 1.0, 1e9, 1e300}) {
          const Footprint f{{at, -at}, {reach, 0.3 * reach}, {-0.2 * reach, reach}};
          SampleCounters c;
          const glm::vec4 v = filter->sample(f, c);
          const std::string where = info.name + " " + std::string(to_string(wrap)) + " at " +
                                    std::to_string(at) + " reach " + std::to_string(reach);
          EXPECT_TRUE(std::isfinite(v.r) && std::isfinite(v.g) && std::isfinite(v.b)) << where;
          EXPECT_GE(v.r, -1e-6f) << where;
          EXPECT_LE(v.r, 1.0f + 1e-6f) << where;
          EXPECT_LE(c.fetches.texels, kMaxFetches) << where;
        }
      }
    }
  }
}

// A repeated checker seen through a footprint of thousands of periods is its mean, grey.
TEST(TextureLimits, EwasHugeRepeatedFootprintIsTheTexturesMean) {
  const Texture t = checker(WrapMode::repeat);
  const TextureFilterInfo& info = TextureFilterRegistry::instance().get("ewa");
  const auto ewa = info.create(resolve_options(info.name, info.options, {}), t);
  for (const double at : {0.3, 1e9, -1e12}) {
    SampleCounters c;
    const glm::vec4 v = ewa->sample({{at, at}, {1e4, 0}, {0, 1e4}}, c);
    EXPECT_NEAR(v.g, 0.5f, 1e-3f) << at;
  }
}

TEST(TextureLimits, TheClosedFormTruthKeepsItsSquareBudgetAndCountsWhatItLeftOut) {
  Scene scene = load_scene(kScenes / "texture_checker_horizon.json");
  scene.image.width = 64;
  scene.image.height = 48;
  const ScreenScene screen = build_screen_scene(scene);
  const VisibilityFrame visible =
      run_visibility(VisibilityRegistry::instance().get("zbuffer"), {}, screen).frame;
  const TexturedFrame enough = checker_closed_form_truth(scene, screen, visible);
  EXPECT_EQ(enough.counters.get("texture/closed_form_over_budget_pixels"), 0.0)
      << "the shipped scene fits";
  const double squares = enough.counters.get("texture/closed_form_squares");
  ASSERT_GT(squares, 1000.0);
  const auto budget = static_cast<std::size_t>(squares / 4);
  const TexturedFrame short_of = checker_closed_form_truth(scene, screen, visible, budget);
  EXPECT_LE(short_of.counters.get("texture/closed_form_squares"), static_cast<double>(budget));
  EXPECT_GT(short_of.counters.get("texture/closed_form_over_budget_pixels"), 0.0);
  EXPECT_LT(short_of.counters.get("texture/samples"), enough.counters.get("texture/samples"));
}

}  // namespace
}  // namespace cgw
