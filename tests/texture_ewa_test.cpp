// ewa, the family's quality reference: its ellipse, its Gaussian's width, and where it does and
// does not beat aniso, against the box truth (the pixel's own box) and against a truth weighted
// by ewa's own Gaussian. docs/measurements/texture-history.md ("Why ewa lost to aniso") has the
// numbers.
#include <gtest/gtest.h>

#include <filesystem>
#include <map>

#include "scene/scene_loader.h"
#include "texture/gaussian_weight.h"
#include "texture/registry.h"
#include "texture/texture_experiment.h"
#include "texture/texture_source.h"

namespace cgw {
namespace {

std::unique_ptr<TextureFilter> ewa_on(const Texture& t, OptionValues o = {}) {
  const TextureFilterInfo& info = TextureFilterRegistry::instance().get("ewa");
  return info.create(resolve_options(info.name, info.options, o), t);
}

TEST(TextureEwa, PicksItsLevelFromTheEllipsesTrueMinorAxis) {
  TextureDesc d;
  d.procedural = ProceduralKind::checker;
  d.width = d.height = 256;
  const Texture t = make_texture(d, "test");
  // Two long derivative vectors 3.6 degrees apart, (64, +-2) texels: the shorter is 64 texels
  // long, but the ellipse they span has semi-axes sqrt(8192) = 90.5 and sqrt(8) = 2.83.
  const Footprint f{{0.5, 0.5}, glm::dvec2(64, 2) / 256.0, glm::dvec2(64, -2) / 256.0};
  SampleCounters c;
  ewa_on(t, {{"max-aniso", "64"}})->sample(f, c);
  EXPECT_NEAR(c.lod, 0.5, 1e-6);  // log2(2.83 / minor-texels 2); the shorter vector would give 5
  ewa_on(t)->sample(f, c);
  EXPECT_NEAR(c.lod, 1.5, 1e-6);  // max-aniso 16 lengthens the minor axis to 90.5 / 16
}

TEST(TextureEwa, ItsGaussianHasThePixelBoxsVariance) {
  const auto variance = [](double alpha) {  // per axis, over the unit disc, by midpoint sums
    constexpr int kSteps = 400;
    double weight = 0, second = 0;
    for (int i = 0; i < kSteps; ++i) {
      for (int j = 0; j < kSteps; ++j) {
        const double x = -1 + (i + 0.5) * 2 / kSteps, y = -1 + (j + 0.5) * 2 / kSteps;
        const double w = gaussian_pixel_weight(x * x + y * y, alpha);
        weight += w;
        second += w * x * x;
      }
    }
    return second / weight;
  };
  constexpr double kBox = 1.0 / 12;  // a unit box's variance
  EXPECT_NEAR(variance(kBoxMatchedGaussAlpha), kBox, 0.05 * kBox);
  EXPECT_GT(variance(2.0), 1.5 * kBox);  // pbrt's width
}

struct Errors {
  double box = 0, gaussian = 0;
};

std::map<std::string, Errors> errors_on(const std::string& file) {
  const Scene scene = load_scene(std::filesystem::path(CGW_SOURCE_DIR) / "scenes" / file);
  const TextureExperiment e = run_texture_experiment(
      scene, parse_texture_choices("aniso,ewa,ewa:gauss-alpha=2:minor-texels=1"), 12, 1,
      Derivatives::analytic, true);
  std::map<std::string, Errors> out;
  for (const TextureResult& r : e.results)
    out[r.choice.label] = {r.error.rmse, r.error_gaussian->rmse};
  return out;
}

TEST(TextureEwa, BeatsAnisoUnlessTheFootprintIsAxisAlignedAndTheTruthABox) {
  for (const char* file :
       {"texture_checker_horizon.json", "texture_checker_roll225.json",
        "texture_checker_roll45.json", "texture_text_page.json", "texture_zone_plate.json"}) {
    SCOPED_TRACE(file);
    const auto e = errors_on(file);
    // Against its own Gaussian weight, ewa is the better filter everywhere.
    EXPECT_LT(e.at("ewa").gaussian, e.at("aniso").gaussian);
    // pbrt's width and level (the defaults before they were measured) lose to the defaults.
    EXPECT_LT(e.at("ewa").box, e.at("ewa:gauss-alpha=2:minor-texels=1").box);
    if (std::string(file) == "texture_checker_horizon.json") {
      // On the flat floor aniso's equal-weight probes along the major axis are a box like the
      // truth's, and a Gaussian is not a box: measured 0.0304 against ewa's 0.0321.
      EXPECT_LT(e.at("aniso").box, e.at("ewa").box);
    } else {
      EXPECT_LT(e.at("ewa").box, e.at("aniso").box);
    }
  }
}

}  // namespace
}  // namespace cgw
