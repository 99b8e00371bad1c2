// Conformance-style checks of texel addressing and level selection (OpenGL 4.6 sections
// 8.14.1-8.14.3), with oracles written out by hand from the spec's formulas.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdint>
#include <cstring>

#include "texture/footprint.h"
#include "texture/mip_sampling.h"
#include "texture/registry.h"
#include "texture/texture_source.h"
#include "texture/wrap.h"

namespace cgw {
namespace {

constexpr int B = kBorderTexel;

struct WrapCase {
  WrapMode mode;
  int size;
  int expected[5];  // at i = -1, 0, size - 1, size, 2 size
};

TEST(TextureWrap, EveryModeMatchesTheSpecAtTheEdgesOfNpotSizes) {
  const WrapCase cases[] = {
      {WrapMode::repeat, 5, {4, 0, 4, 0, 0}},
      {WrapMode::repeat, 7, {6, 0, 6, 0, 0}},
      {WrapMode::mirrored_repeat, 5, {0, 0, 4, 4, 0}},
      {WrapMode::mirrored_repeat, 7, {0, 0, 6, 6, 0}},
      {WrapMode::clamp_to_edge, 5, {0, 0, 4, 4, 4}},
      {WrapMode::clamp_to_edge, 1, {0, 0, 0, 0, 0}},
      {WrapMode::clamp_to_border, 5, {B, 0, 4, B, B}},
      {WrapMode::clamp_to_border, 3, {B, 0, 2, B, B}},
  };
  for (const WrapCase& c : cases) {
    const int at[5] = {-1, 0, c.size - 1, c.size, 2 * c.size};
    for (int k = 0; k < 5; ++k) {
      EXPECT_EQ(wrap_texel(at[k], c.size, c.mode), c.expected[k])
          << to_string(c.mode) << " size " << c.size << " i " << at[k];
    }
  }
  // Mirrored repeat continues the mirror: -2 -> 1, 2 size + 1 -> 1 (size 5).
  EXPECT_EQ(wrap_texel(-2, 5, WrapMode::mirrored_repeat), 1);
  EXPECT_EQ(wrap_texel(11, 5, WrapMode::mirrored_repeat), 1);
  EXPECT_EQ(wrap_texel(-6, 5, WrapMode::repeat), 4);
}

// Levels whose every texel says where it is: r = level, g = i, b = j.
Texture coded_levels(int w, int h, WrapMode s, WrapMode t) {
  Texture tex;
  tex.sampling = {s, t, glm::vec4(-1.0f)};
  for (int level = 0;; ++level) {
    TextureLevel l(w, h);
    for (int j = 0; j < h; ++j) {
      for (int i = 0; i < w; ++i) l.at(i, j) = glm::vec4(float(level), float(i), float(j), 1.0f);
    }
    tex.levels.push_back(l);
    if (w == 1 && h == 1) break;
    w = next_level_side(w);
    h = next_level_side(h);
  }
  return tex;
}

TEST(TextureWrap, NearestAppliesTheWrapAtEveryMipLevel) {
  for (WrapMode mode : {WrapMode::repeat, WrapMode::mirrored_repeat, WrapMode::clamp_to_edge,
                        WrapMode::clamp_to_border}) {
    const Texture tex = coded_levels(13, 7, mode, mode);  // NPOT: 13x7, 6x3, 3x1, 1x1
    for (std::size_t level = 0; level < tex.levels.size(); ++level) {
      const TextureLevel& l = tex.levels[level];
      for (int i : {-1, 0, l.width - 1, l.width, 2 * l.width}) {
        FetchCount count;
        const glm::dvec2 uv((i + 0.5) / l.width, 0.5 / l.height);
        const glm::vec4 got = sample_nearest(l, tex.sampling, uv, count);
        const int wi = wrap_texel(i, l.width, mode);
        if (wi == kBorderTexel) {
          EXPECT_EQ(got, glm::vec4(-1.0f)) << to_string(mode) << " level " << level << " i " << i;
        } else {
          EXPECT_EQ(got, glm::vec4(float(level), float(wi), 0.0f, 1.0f))
              << to_string(mode) << " i " << i;
        }
        EXPECT_EQ(count.texels, 1u);
      }
    }
  }
}

// The filters take sample_nearest_repeat_pow2 and sample_bilinear_repeat_pow2 when every level
// repeats and has power-of-two sides; they must read the same texels with the same weights, to the
// bit, at any uv (negative, far out, exactly on texel centres), and the check must refuse every
// other case.
TEST(TextureWrap, RepeatPowerOfTwoFastPathsAreNearestAndBilinearToTheBitAndOnlyForThatCase) {
  const Texture tex = coded_levels(16, 4, WrapMode::repeat, WrapMode::repeat);
  ASSERT_TRUE(all_repeat_power_of_two(tex.levels, tex.sampling));
  std::uint64_t state = 12345;
  const auto next = [&] {  // xorshift: uniform in [-40, 40)
    state ^= state << 13, state ^= state >> 7, state ^= state << 17;
    return static_cast<double>(state % 8000000) / 100000.0 - 40.0;
  };
  for (int k = 0; k < 20000; ++k) {
    const glm::dvec2 uv =
        k % 10 == 0 ? glm::dvec2(std::floor(next()) + 0.5 / 16, 0.125) : glm::dvec2(next(), next());
    for (const TextureLevel& level : tex.levels) {
      FetchCount general, fast;
      const glm::vec4 a = sample_bilinear(level, tex.sampling, uv, general);
      const glm::vec4 b = sample_bilinear_repeat_pow2(level, uv, fast);
      ASSERT_EQ(std::memcmp(&a, &b, sizeof a), 0)
          << uv.x << "," << uv.y << " level " << level.width;
      const glm::vec4 c = sample_nearest(level, tex.sampling, uv, general);
      const glm::vec4 d = sample_nearest_repeat_pow2(level, uv, fast);
      ASSERT_EQ(std::memcmp(&c, &d, sizeof c), 0)
          << uv.x << "," << uv.y << " level " << level.width;
      ASSERT_EQ(general.texels, fast.texels);
    }
  }
  EXPECT_FALSE(all_repeat_power_of_two(
      coded_levels(12, 4, WrapMode::repeat, WrapMode::repeat).levels, tex.sampling));
  for (WrapMode other :
       {WrapMode::mirrored_repeat, WrapMode::clamp_to_edge, WrapMode::clamp_to_border}) {
    const Texture s = coded_levels(16, 4, other, WrapMode::repeat),
                  t = coded_levels(16, 4, WrapMode::repeat, other);
    EXPECT_FALSE(all_repeat_power_of_two(s.levels, s.sampling));
    EXPECT_FALSE(all_repeat_power_of_two(t.levels, t.sampling));
  }
}

TEST(TextureWrap, BilinearAtTheCornerBlendsThreeBorderTexels) {
  const Texture tex = coded_levels(5, 3, WrapMode::clamp_to_border, WrapMode::clamp_to_border);
  FetchCount count;
  const glm::vec4 got = sample_bilinear(tex.base(), tex.sampling, {0.0, 0.0}, count);
  // i0 = floor(0 - 1/2) = -1, alpha = 1/2: three of the four texels are the border (-1).
  const glm::vec4 expected = 0.25f * glm::vec4(0, 0, 0, 1) + 0.75f * glm::vec4(-1.0f);
  EXPECT_EQ(got, expected);
  EXPECT_EQ(count.texels, 4u);
  // Repeat wraps the same footprint onto the far edge: (4, 2), (0, 2), (4, 0), (0, 0).
  const Texture rep = coded_levels(5, 3, WrapMode::repeat, WrapMode::repeat);
  const glm::vec4 r = sample_bilinear(rep.base(), rep.sampling, {0.0, 0.0}, count);
  EXPECT_FLOAT_EQ(r.g, 2.0f);  // mean of i = 4, 0, 4, 0
  EXPECT_FLOAT_EQ(r.b, 1.0f);  // mean of j = 2, 2, 0, 0
}

Footprint isotropic(double rho, int w, int h) {
  return {{0.3, 0.6}, {rho / w, 0.0}, {0.0, rho / h}};
}

TEST(TextureLod, LambdaIsLog2OfTheLongerDerivativeInTexels) {
  EXPECT_DOUBLE_EQ(unclamped_lod(isotropic(8.0, 256, 64), 256, 64), 3.0);
  const Footprint f{{0, 0}, {3.0 / 100, 4.0 / 100}, {0.0, 1.0 / 100}};  // |(3, 4)| = 5 texels
  EXPECT_DOUBLE_EQ(unclamped_lod(f, 100, 100), std::log2(5.0));
  EXPECT_TRUE(std::isinf(unclamped_lod(Footprint{}, 4, 4)));
  EXPECT_DOUBLE_EQ(clamp_lod(2.0, {0.5, -1, 10}), 2.5);
  EXPECT_DOUBLE_EQ(clamp_lod(2.0, {0.0, 3, 10}), 3.0);
  EXPECT_DOUBLE_EQ(clamp_lod(20.0, {0.0, 0, 4}), 4.0);
}

TEST(TextureLod, NearestLevelSwitchesAtHalfIntegers) {
  EXPECT_EQ(nearest_level(0.5, 8).level0, 0);
  EXPECT_EQ(nearest_level(0.5001, 8).level0, 1);
  EXPECT_EQ(nearest_level(1.5, 8).level0, 1);
  EXPECT_EQ(nearest_level(1.5001, 8).level0, 2);
  EXPECT_EQ(nearest_level(30.0, 8).level0, 8);
  const LevelChoice l = linear_levels(2.25, 8);
  EXPECT_EQ(l.level0, 2);
  EXPECT_EQ(l.level1, 3);
  EXPECT_FLOAT_EQ(l.weight1, 0.25f);
  EXPECT_EQ(linear_levels(9.0, 8).level0, 8);
}

// The colour-coded mip texture through the registered filters: the colour says the level.
glm::vec4 through(const std::string& filter, double rho, OptionValues options = {}) {
  TextureDesc d;
  d.procedural = ProceduralKind::mip_levels;
  d.width = d.height = 64;
  const Texture tex = make_texture(d, "test");
  const TextureFilterInfo& info = TextureFilterRegistry::instance().get(filter);
  const auto f = info.create(resolve_options(info.name, info.options, options), tex);
  SampleCounters c;
  return f->sample(isotropic(rho, 64, 64), c);
}

TEST(TextureLod, ColourCodedLevelsShowTheLevelSelectedAtLodBoundaries) {
  const auto level = [](int k) { return mip_level_color(k); };
  // nearest-mip-nearest: lambda <= 1/2 is magnification (c = 1/2), bilinear on level 0.
  EXPECT_EQ(through("nearest-mip-nearest", std::exp2(0.49)), level(0));
  EXPECT_EQ(through("nearest-mip-nearest", std::exp2(0.51)), level(1));
  EXPECT_EQ(through("nearest-mip-nearest", std::exp2(1.49)), level(1));
  EXPECT_EQ(through("nearest-mip-nearest", std::exp2(1.51)), level(2));
  EXPECT_EQ(through("linear-mip-nearest", std::exp2(2.6)), level(3));
  // Bias moves the choice; the clamps bound it.
  EXPECT_EQ(through("nearest-mip-nearest", std::exp2(0.3), {{"lod-bias", "1"}}), level(1));
  EXPECT_EQ(through("nearest-mip-nearest", 32.0, {{"max-lod", "1"}}), level(1));
  EXPECT_EQ(through("nearest-mip-nearest", 1.0, {{"min-lod", "2"}}), level(2));
  EXPECT_EQ(through("nearest-mip-nearest", 1e6), level(6));  // the 1x1 level of 64x64
  // Trilinear blends the two levels around lambda by frac(lambda).
  const glm::vec4 t = through("trilinear", std::exp2(1.25));
  const glm::vec4 expected = 0.75f * level(1) + 0.25f * level(2);
  for (int ch = 0; ch < 4; ++ch) EXPECT_NEAR(t[ch], expected[ch], 1e-5) << ch;
}

TEST(TextureLod, BadLodOptionsAreRefusedWithTheirNames) {
  EXPECT_THROW(through("trilinear", 1.0, {{"min-lod", "3"}, {"max-lod", "1"}}), UsageError);
  EXPECT_THROW(through("trilinear", 1.0, {{"lod-bias", "x"}}), UsageError);
  EXPECT_THROW(through("aniso", 1.0, {{"max-aniso", "0"}}), UsageError);
  EXPECT_THROW(through("ewa", 1.0, {{"max-aniso", "257"}}), UsageError);
  try {
    through("trilinear", 1.0, {{"mip-kernel", "cubic"}});
    ADD_FAILURE() << "expected a UsageError";
  } catch (const UsageError& e) {
    EXPECT_NE(std::string(e.what()).find("lanczos"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace cgw
