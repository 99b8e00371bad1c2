// The colour models of chapter 8 (core/color): every 8-bit colour through each model and back,
// values the textbooks give, the YIQ inverse against one computed in exact arithmetic, the sRGB
// transfer function on every 8-bit code, and the Weber-law levels.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <string>

#include "color/cmy.h"
#include "color/color_model.h"
#include "color/hsl.h"
#include "color/hsv.h"
#include "color/srgb.h"
#include "color/weber_ramp.h"
#include "color/yiq.h"

namespace cgw {
namespace {

constexpr int kCodes = 256;

void expect_near3(const glm::dvec3& got, const glm::dvec3& want, double tolerance,
                  const std::string& what) {
  for (int c = 0; c < 3; ++c) EXPECT_NEAR(got[c], want[c], tolerance) << what << ", channel " << c;
}

// ---- every 8-bit colour, each model: RGB -> model -> RGB rounds to the code it started from ----

class ColorModelRoundTrip : public ::testing::TestWithParam<ColorModelInfo> {};

}  // namespace
// The parameter by its name in test listings (gtest would print its bytes).
void PrintTo(const ColorModelInfo& m, std::ostream* out) { *out << to_string(m.model); }
namespace {

TEST_P(ColorModelRoundTrip, EveryEightBitColourComesBackToTheSameCode) {
  const ColorModelInfo& m = GetParam();
  std::uint64_t wrong = 0;
  int first_wrong = -1;
  double largest_error = 0.0;
  for (int r = 0; r < kCodes; ++r) {
    for (int g = 0; g < kCodes; ++g) {
      for (int b = 0; b < kCodes; ++b) {
        const glm::dvec3 rgb = glm::dvec3(r, g, b) / 255.0;
        const glm::dvec3 back = m.to_rgb(m.from_rgb(rgb));
        const glm::dvec3 error = glm::abs(back - rgb);
        largest_error = std::max({largest_error, error.r, error.g, error.b});
        const bool same = std::lround(back.r * 255.0) == r && std::lround(back.g * 255.0) == g &&
                          std::lround(back.b * 255.0) == b;
        if (!same && wrong++ == 0) first_wrong = (r << 16) | (g << 8) | b;
      }
    }
  }
  EXPECT_EQ(wrong, 0u) << to_string(m.model) << ": first colour not coming back: #" << std::hex
                       << first_wrong;
  EXPECT_LT(largest_error, 1e-12) << to_string(m.model);
  std::printf("%s: largest |RGB -> %s -> RGB - RGB| over all 2^24 colours: %.3g\n",
              std::string(to_string(m.model)).c_str(), std::string(to_string(m.model)).c_str(),
              largest_error);
}

INSTANTIATE_TEST_SUITE_P(EveryModel, ColorModelRoundTrip, ::testing::ValuesIn(color_models()),
                         [](const ::testing::TestParamInfo<ColorModelInfo>& p) {
                           return std::string(to_string(p.param.model));
                         });

// ---- names ----

TEST(ColorModels, NamesParseBackToTheirModelAndUnknownNamesDoNot) {
  for (const ColorModelInfo& m : color_models()) {
    EXPECT_EQ(color_model_from_string(to_string(m.model)), m.model);
    EXPECT_EQ(&color_model_info(m.model), &m) << "the registry is in the order of the enum";
  }
  EXPECT_EQ(to_string(ColorModel::hsl), "hsl");
  EXPECT_FALSE(color_model_from_string("HSV").has_value());
  EXPECT_FALSE(color_model_from_string("lab").has_value());
  EXPECT_EQ(channel_names(ColorModel::hsv), (std::array<std::string_view, 3>{"H", "S", "V"}));
  EXPECT_EQ(channel_names(ColorModel::yiq), (std::array<std::string_view, 3>{"Y", "I", "Q"}));
  EXPECT_EQ(channel_names(ColorModel::cmy), (std::array<std::string_view, 3>{"C", "M", "Y"}));
}

// ---- known values ----

TEST(Cmy, IsWhiteMinusRgb) {
  EXPECT_EQ(rgb_to_cmy({1.0, 0.0, 0.0}), glm::dvec3(0.0, 1.0, 1.0))
      << "red is magenta + yellow ink";
  EXPECT_EQ(rgb_to_cmy({1.0, 1.0, 1.0}), glm::dvec3(0.0)) << "white is no ink";
  EXPECT_EQ(cmy_to_rgb({1.0, 1.0, 1.0}), glm::dvec3(0.0)) << "all three inks are black";
}

TEST(Hsv, PrimariesAndSecondariesSitAtTheCornersOfTheHexcone) {
  EXPECT_EQ(rgb_to_hsv({1.0, 0.0, 0.0}), glm::dvec3(0.0, 1.0, 1.0)) << "pure red";
  EXPECT_EQ(rgb_to_hsv({1.0, 1.0, 0.0}), glm::dvec3(60.0, 1.0, 1.0)) << "yellow";
  EXPECT_EQ(rgb_to_hsv({0.0, 1.0, 0.0}), glm::dvec3(120.0, 1.0, 1.0)) << "green";
  EXPECT_EQ(rgb_to_hsv({0.0, 1.0, 1.0}), glm::dvec3(180.0, 1.0, 1.0)) << "cyan";
  EXPECT_EQ(rgb_to_hsv({0.0, 0.0, 1.0}), glm::dvec3(240.0, 1.0, 1.0)) << "blue";
  EXPECT_EQ(rgb_to_hsv({1.0, 0.0, 1.0}), glm::dvec3(300.0, 1.0, 1.0)) << "magenta";
  EXPECT_EQ(rgb_to_hsv({0.0, 0.0, 0.0}), glm::dvec3(0.0)) << "black: no hue, no saturation";
  EXPECT_EQ(rgb_to_hsv({0.5, 0.5, 0.5}), glm::dvec3(0.0, 0.0, 0.5)) << "a grey: value only";
  EXPECT_EQ(rgb_to_hsv({1.0, 0.5, 0.0}), glm::dvec3(30.0, 1.0, 1.0))
      << "orange, half way to yellow";
  EXPECT_EQ(hsv_to_rgb({0.0, 1.0, 1.0}), glm::dvec3(1.0, 0.0, 0.0));
  EXPECT_EQ(hsv_to_rgb({360.0, 1.0, 1.0}), glm::dvec3(1.0, 0.0, 0.0)) << "360 degrees is 0";
  EXPECT_EQ(hsv_to_rgb({-120.0, 1.0, 1.0}), glm::dvec3(0.0, 0.0, 1.0)) << "-120 degrees is blue";
  EXPECT_EQ(hsv_to_rgb({210.0, 0.0, 0.25}), glm::dvec3(0.25))
      << "no saturation: the hue is ignored";
}

TEST(Hsl, MidGreyHasNoHueNoSaturationAndHalfLightness) {
  EXPECT_EQ(rgb_to_hsl({0.5, 0.5, 0.5}), glm::dvec3(0.0, 0.0, 0.5));
  EXPECT_EQ(hsl_to_rgb({0.0, 0.0, 0.5}), glm::dvec3(0.5));
  EXPECT_EQ(rgb_to_hsl({1.0, 1.0, 1.0}), glm::dvec3(0.0, 0.0, 1.0)) << "white: the upper apex";
  EXPECT_EQ(rgb_to_hsl({0.0, 0.0, 0.0}), glm::dvec3(0.0)) << "black: the lower apex";
}

TEST(Hsl, PureHuesLieOnTheRimAtHalfLightness) {
  EXPECT_EQ(rgb_to_hsl({1.0, 0.0, 0.0}), glm::dvec3(0.0, 1.0, 0.5));
  EXPECT_EQ(rgb_to_hsl({0.0, 1.0, 1.0}), glm::dvec3(180.0, 1.0, 0.5));
  EXPECT_EQ(hsl_to_rgb({240.0, 1.0, 0.5}), glm::dvec3(0.0, 0.0, 1.0));
  EXPECT_EQ(hsl_to_rgb({60.0, 1.0, 0.5}), glm::dvec3(1.0, 1.0, 0.0));
  // Pink (1, 0.5, 0.5): L = 0.75 > 0.5, so S = (max - min) / (2 - max - min) = 0.5 / 0.5 = 1.
  expect_near3(rgb_to_hsl({1.0, 0.5, 0.5}), {0.0, 1.0, 0.75}, 1e-15, "pink");
  // Dark red (0.5, 0, 0): L = 0.25 <= 0.5, so S = (max - min) / (max + min) = 1.
  expect_near3(rgb_to_hsl({0.5, 0.0, 0.0}), {0.0, 1.0, 0.25}, 1e-15, "dark red");
}

TEST(Yiq, WhiteIsFullLuminanceAndNoChrominance) {
  const glm::dvec3 row_sums(kRgbToYiq[0][0] + kRgbToYiq[0][1] + kRgbToYiq[0][2],
                            kRgbToYiq[1][0] + kRgbToYiq[1][1] + kRgbToYiq[1][2],
                            kRgbToYiq[2][0] + kRgbToYiq[2][1] + kRgbToYiq[2][2]);
  expect_near3(rgb_to_yiq({1.0, 1.0, 1.0}), row_sums, 1e-12, "white against the row sums");
  expect_near3(row_sums, {1.0, 0.0, 0.0}, 1e-12, "NTSC's row sums");
  expect_near3(rgb_to_yiq({0.5, 0.5, 0.5}), {0.5, 0.0, 0.0}, 1e-12, "a grey carries no I or Q");
  expect_near3(rgb_to_yiq({1.0, 0.0, 0.0}), {0.299, 0.596, 0.212}, 1e-15, "red: the first column");
}

TEST(Yiq, InverseIsTheMatrixInverseComputedInExactArithmetic) {
  // The inverse of the decimal matrix, computed with rational numbers (Python's fractions) and
  // rounded to double only at the end.
  constexpr Matrix3 kExact = {{
      {1.0, 0.9556880603611567, 0.6198580944563707},
      {1.0, -0.2715817969440586, -0.6468738161384013},
      {1.0, -1.108177326682662, 1.7050645599191818},
  }};
  for (int r = 0; r < 3; ++r) {
    for (int c = 0; c < 3; ++c) {
      EXPECT_NEAR(kYiqToRgb[r][c], kExact[r][c], 1e-15) << "row " << r << ", column " << c;
      double product = 0.0;  // (M^-1 M)[r][c]
      for (int k = 0; k < 3; ++k) product += kYiqToRgb[r][k] * kRgbToYiq[k][c];
      EXPECT_NEAR(product, r == c ? 1.0 : 0.0, 1e-15) << "row " << r << ", column " << c;
    }
  }
  expect_near3(yiq_to_rgb({1.0, 0.0, 0.0}), glm::dvec3(1.0), 1e-15, "Y = 1 alone is white");
}

TEST(ColorModels, ChannelRangesAreWhatTheRgbCubeReaches) {
  // YIQ's I and Q reach their ends at corners of the cube: red / cyan for I, magenta / green for Q.
  const auto& yiq = color_model_info(ColorModel::yiq).ranges;
  EXPECT_NEAR(rgb_to_yiq({1.0, 0.0, 0.0}).y, yiq[1].max, 1e-15);
  EXPECT_NEAR(rgb_to_yiq({0.0, 1.0, 1.0}).y, yiq[1].min, 1e-15);
  EXPECT_NEAR(rgb_to_yiq({1.0, 0.0, 1.0}).z, yiq[2].max, 1e-15);
  EXPECT_NEAR(rgb_to_yiq({0.0, 1.0, 0.0}).z, yiq[2].min, 1e-15);
  EXPECT_EQ(color_model_info(ColorModel::hsv).ranges[0].max, 360.0);
}

// ---- sRGB ----

TEST(Srgb, EveryEightBitCodeDecodesAndEncodesBackToItself) {
  for (int code = 0; code < kCodes; ++code) {
    const float linear = srgb_to_linear(static_cast<float>(code) / 255.0f);
    EXPECT_EQ(int(linear_to_srgb8(linear)), code);
    // Against the IEC 61966-2-1 decoding written out here in double.
    const double c = code / 255.0;
    const double want = c <= 0.04045 ? c / 12.92 : std::pow((c + 0.055) / 1.055, 2.4);
    EXPECT_NEAR(linear, want, 1e-6) << "code " << code;
  }
}

TEST(Srgb, EncodingClampsAndKnowsItsLandmarks) {
  EXPECT_EQ(linear_to_srgb8(-1.0f), 0);
  EXPECT_EQ(linear_to_srgb8(2.0f), 255);
  EXPECT_EQ(linear_to_srgb8(0.5f), 188) << "half the light is code 188, not 128";
  EXPECT_EQ(linear_to_srgb(0.0f), 0.0f);
  EXPECT_NEAR(linear_to_srgb(0.0031308f), 0.04045f, 1e-6f) << "the two pieces meet";
  EXPECT_NEAR(srgb_to_linear(0.04045f), 0.0031308f, 1e-7f);
  const glm::vec4 c = srgb_to_linear(glm::vec4(1.0f, 0.0f, 0.5f, 0.25f));
  EXPECT_EQ(c.a, 0.25f) << "alpha is not encoded";
}

// ---- Weber's law ----

TEST(WeberRamp, LevelsRunFromY0ToOneInEqualRatios) {
  const int n = 16;
  const double y0 = 0.02;
  const std::vector<double> y = weber_levels(n, y0);
  ASSERT_EQ(y.size(), std::size_t(n + 1));
  EXPECT_DOUBLE_EQ(y.front(), y0);
  EXPECT_DOUBLE_EQ(y.back(), 1.0);
  const double ratio = std::pow(1.0 / y0, 1.0 / n);
  for (int i = 1; i <= n; ++i)
    EXPECT_NEAR(y[std::size_t(i)] / y[std::size_t(i - 1)], ratio, 1e-12) << i;
  const std::vector<double> l = linear_levels(n, y0);
  EXPECT_DOUBLE_EQ(l.front(), y0);
  EXPECT_DOUBLE_EQ(l.back(), 1.0);
  for (int i = 1; i <= n; ++i)
    EXPECT_NEAR(l[std::size_t(i)] - l[std::size_t(i - 1)], (1.0 - y0) / n, 1e-15) << i;
}

}  // namespace
}  // namespace cgw
