// Z-buffer depth formats: what each stores, and how much depth order each loses on the
// depth-precision scenes (far/near from 1e1 to 1e6), against the exact reference.
#include "raster/depth_format.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>
#include <limits>

#include "measure/visibility_experiment.h"
#include "scene/scene_loader.h"

namespace cgw {
namespace {

const std::filesystem::path kScenes = std::filesystem::path(CGW_SOURCE_DIR) / "scenes";

TEST(DepthFormat, NamesRoundTrip) {
  for (DepthFormat f :
       {DepthFormat::float32, DepthFormat::fixed24, DepthFormat::fixed16, DepthFormat::reversed}) {
    EXPECT_EQ(depth_format_from_string(to_string(f)), f);
  }
  EXPECT_FALSE(depth_format_from_string("float64").has_value());
}

TEST(DepthFormat, FixedPointRoundsToTheNearestStepAndClamps) {
  EXPECT_EQ(FixedDepth<16>::encode(0.0), 0u);
  EXPECT_EQ(FixedDepth<16>::encode(1.0), 65535u);
  EXPECT_EQ(FixedDepth<16>::encode(1.5), 65535u);
  EXPECT_EQ(FixedDepth<16>::encode(-0.1), 0u);
  EXPECT_EQ(FixedDepth<16>::encode(0.5 / 65535.0 * 0.99), 0u);
  EXPECT_EQ(FixedDepth<16>::encode(0.5 / 65535.0 * 1.01), 1u);
  EXPECT_EQ(FixedDepth<24>::encode(1.0), (1u << 24) - 1);
}

TEST(DepthFormat, EveryFormatKeepsOrderAndSmallerIsNearer) {
  const double a = 0.3, b = 0.7;
  EXPECT_LT(Float32Depth::encode(a), Float32Depth::encode(b));
  EXPECT_LT(FixedDepth<24>::encode(a), FixedDepth<24>::encode(b));
  EXPECT_LT(FixedDepth<16>::encode(a), FixedDepth<16>::encode(b));
  EXPECT_LT(ReversedFloat32Depth::encode(a), ReversedFloat32Depth::encode(b));
  EXPECT_NEAR(ReversedFloat32Depth::decode(ReversedFloat32Depth::encode(b)), b, 1e-7);
}

TEST(DepthFormat, ReversedZResolvesDepthsNearFarThatFloat32Merges) {
  // Near z_w = 1 float32 steps by 2^-24 ~ 6e-8; 1 - z_w as a float has steps ~1e-15 here.
  const double z1 = 1.0 - 1e-8, z2 = 1.0 - 2e-8;
  EXPECT_EQ(Float32Depth::encode(z1), Float32Depth::encode(z2));
  EXPECT_NE(ReversedFloat32Depth::encode(z1), ReversedFloat32Depth::encode(z2));
}

struct FormatErrors {
  std::uint64_t float32 = 0, fixed24 = 0, fixed16 = 0, reversed = 0;
  bool coplanar_to_lower_id = true;
};

FormatErrors errors_at(int exponent) {
  const Scene scene =
      load_scene(kScenes / ("depth_precision_1e" + std::to_string(exponent) + ".json"));
  const auto choices = parse_visibility_choices(
      "zbuffer:depth-format=float32,zbuffer:depth-format=fixed24,"
      "zbuffer:depth-format=fixed16,zbuffer:depth-format=reversed-z");
  const VisibilityExperiment e =
      run_visibility_experiment(build_screen_scene(scene), choices, {}, 1);
  FormatErrors out;
  out.float32 = e.results[0].error.pixels_differing;
  out.fixed24 = e.results[1].error.pixels_differing;
  out.fixed16 = e.results[2].error.pixels_differing;
  out.reversed = e.results[3].error.pixels_differing;
  // The last two polygons are exactly coplanar and overlap: the higher id must show only where
  // the lower one is absent, in every format as in the reference.
  const PolygonId higher = static_cast<PolygonId>(scene.polygons.size());
  const auto ref_count = std::count(e.reference.ids.begin(), e.reference.ids.end(), higher);
  for (const VisibilityResult& r : e.results) {
    out.coplanar_to_lower_id &=
        std::count(r.run.frame.ids.begin(), r.run.frame.ids.end(), higher) == ref_count;
  }
  return out;
}

TEST(DepthFormat, ErrorsGrowWithFarOverNearAndReversedZNeverLosesTheGap) {
  std::uint64_t previous_fixed16 = 0;
  for (int exponent = 1; exponent <= 6; ++exponent) {
    SCOPED_TRACE("far/near = 1e" + std::to_string(exponent));
    const FormatErrors e = errors_at(exponent);
    EXPECT_TRUE(e.coplanar_to_lower_id) << "coplanar faces tie exactly; the lower id wins";
    EXPECT_EQ(e.reversed, 0u) << "reversed-Z keeps a 1e-4 relative gap at every distance";
    EXPECT_GE(e.fixed16, e.float32) << "16 bits are never better than float32 here";
    EXPECT_GE(e.fixed16, previous_fixed16) << "a larger range never helps";
    previous_fixed16 = e.fixed16;
    // float32's step near z = 1 (2^-24) is 4.8e-5 of the distance at 0.8 far for far/near =
    // 1e3, and 4.8e-4 at 1e4: the 1e-4 gap is lost from 1e4 on (docs/visibility.md).
    if (exponent <= 3) {
      EXPECT_EQ(e.float32, 0u);
    } else {
      EXPECT_GT(e.float32, 0u) << "the far tiles z-fight in float32";
    }
    EXPECT_GT(e.fixed16, 0u) << "16 bits lose a 1e-4 gap even at far/near = 10";
  }
}

TEST(DepthFormat, UnknownFormatIsAUsageErrorListingTheValidOnes) {
  try {
    parse_visibility_choices("zbuffer:depth-format=float64");
    FAIL() << "expected UsageError";
  } catch (const UsageError& e) {
    EXPECT_NE(std::string(e.what()).find("reversed-z"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace cgw

namespace cgw {
namespace {

TEST(ZBuffer, AnyThreadCountGivesTheSameIdsDepthsAndCounters) {
  const Scene scene = load_scene(kScenes / "default.json");
  const auto choices =
      parse_visibility_choices("zbuffer:threads=1,zbuffer:threads=2,zbuffer:threads=8");
  const VisibilityExperiment e =
      run_visibility_experiment(build_screen_scene(scene), choices, {}, 1);
  for (std::size_t k = 1; k < e.results.size(); ++k) {
    EXPECT_EQ(e.results[k].run.frame.ids, e.results[0].run.frame.ids);
    EXPECT_EQ(e.results[k].run.frame.depth, e.results[0].run.frame.depth);
    EXPECT_EQ(e.results[k].run.frame.depth_complexity, e.results[0].run.frame.depth_complexity);
    EXPECT_EQ(e.results[k].run.frame.counters.get("visibility/depth_writes"),
              e.results[0].run.frame.counters.get("visibility/depth_writes"));
  }
}

}  // namespace
}  // namespace cgw
