// The image error's measures (RMSE, PSNR, SSIM, largest error) on images whose values are known in
// closed form, and ranking by them: a filter that is slightly off everywhere beats one that is
// badly off in a few places, although it has more pixels beyond one 8-bit step.
#include "measure/image_measure.h"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <vector>

#include "color/srgb.h"
#include "measure/image_error.h"

namespace {

using namespace cgw;

constexpr int kSide = 16;
constexpr std::size_t kPixels = std::size_t(kSide) * kSide;
constexpr double kC1 = 0.01 * 0.01;  // Wang et al.'s (K1 L)^2 with L = 1

// A linear value that encodes exactly to the 8-bit code.
glm::vec3 grey(int code) { return glm::vec3(srgb_to_linear(static_cast<float>(code) / 255.0f)); }

std::vector<glm::vec3> uniform(int code) { return std::vector<glm::vec3>(kPixels, grey(code)); }

std::vector<glm::vec3> checker(int a, int b) {
  std::vector<glm::vec3> out(kPixels);
  for (int y = 0; y < kSide; ++y) {
    for (int x = 0; x < kSide; ++x) out[std::size_t(y * kSide + x)] = grey((x + y) % 2 ? a : b);
  }
  return out;
}

const std::vector<std::uint8_t> kAll(kPixels, 1);

TEST(ImageError, IdenticalImagesHaveSsimOneAndNoError) {
  const ImageError e = image_error(checker(30, 200), checker(30, 200), kAll, kSide, kSide);
  EXPECT_EQ(e.pixels, kPixels);
  EXPECT_DOUBLE_EQ(e.ssim, 1.0);
  EXPECT_EQ(e.rmse, 0.0);
  EXPECT_EQ(e.max_error, 0.0);
  EXPECT_TRUE(std::isinf(e.psnr_db));
  EXPECT_EQ(e.within_one_step, 1.0);
}

TEST(ImageError, UniformImagesMatchTheClosedForms) {
  // Flat windows have no variance: SSIM is its luminance term (2 mu_a mu_b + C1) / (mu_a^2 +
  // mu_b^2 + C1); every channel is 10 codes off.
  const ImageError e = image_error(uniform(100), uniform(110), kAll, kSide, kSide);
  const double a = 100.0 / 255.0, b = 110.0 / 255.0;
  EXPECT_NEAR(e.ssim, (2 * a * b + kC1) / (a * a + b * b + kC1), 1e-12);
  EXPECT_NEAR(e.rmse, 10.0 / 255.0, 1e-12);
  EXPECT_NEAR(e.psnr_db, 20.0 * std::log10(255.0 / 10.0), 1e-9);
  EXPECT_NEAR(e.max_error, 10.0 / 255.0, 1e-12);
  EXPECT_EQ(e.within_one_step, 0.0);
}

TEST(ImageError, AnInvertedPatternHasNegativeSsimAndALowerContrastOneLessThanOne) {
  const ImageError inverted = image_error(checker(0, 255), checker(255, 0), kAll, kSide, kSide);
  EXPECT_LT(inverted.ssim, -0.9) << "structure reversed: the covariance is negative";
  const ImageError faded = image_error(checker(64, 192), checker(0, 255), kAll, kSide, kSide);
  EXPECT_GT(faded.ssim, 0.5);
  EXPECT_LT(faded.ssim, 0.99);
}

TEST(ImageError, SignedLumaErrorIsPositiveWhereTheImageIsBrighter) {
  const std::vector<float> d = signed_luma_errors(uniform(110), uniform(100));
  ASSERT_EQ(d.size(), kPixels);
  EXPECT_NEAR(d[0], 10.0 / 255.0, 1e-6);
  EXPECT_NEAR(signed_luma_errors(uniform(100), uniform(110))[5], -10.0 / 255.0, 1e-6);
}

TEST(ImageMeasure, NamesRoundTripAndUnknownNamesAreRefused) {
  for (ImageMeasure m : kImageMeasures)
    EXPECT_EQ(image_measure_from_string(to_string(m)), m) << to_string(m);
  EXPECT_FALSE(image_measure_from_string("pixels"));
  EXPECT_EQ(image_measure_names(), "rmse, psnr, ssim or max");
  EXPECT_EQ(kDefaultImageMeasure, ImageMeasure::rmse);
  EXPECT_TRUE(higher_is_better(ImageMeasure::psnr));
  EXPECT_TRUE(higher_is_better(ImageMeasure::ssim));
  EXPECT_FALSE(higher_is_better(ImageMeasure::rmse));
  EXPECT_FALSE(higher_is_better(ImageMeasure::max));
}

TEST(ImageMeasure, ReadsThePanesCountersAndABenchRowsAliases) {
  CounterSet pane;
  pane.set("error/rmse", 0.1);
  pane.set("error/max", 0.4);
  EXPECT_EQ(measure_from_counters(pane, ImageMeasure::rmse), 0.1);
  EXPECT_EQ(measure_from_counters(pane, ImageMeasure::max), 0.4);
  EXPECT_FALSE(measure_from_counters(pane, ImageMeasure::ssim));
  CounterSet bench;
  bench.set("texture/max_error", 0.3);
  bench.set("texture/psnr_db", 31.0);
  EXPECT_EQ(measure_from_counters(bench, ImageMeasure::max), 0.3);
  EXPECT_EQ(measure_from_counters(bench, ImageMeasure::psnr), 31.0);
}

TEST(ImageMeasure, RanksTheSlightlyOffImageAboveTheOneWithFewLargeErrors) {
  // "sharp": a tenth of the pixels half the range off, the rest exact (what nearest does on
  // checker edges); "smooth": every pixel two steps off (what a good filter does).
  const std::vector<glm::vec3> truth = uniform(128);
  std::vector<glm::vec3> sharp = truth;
  for (std::size_t k = 0; k < kPixels; k += 10) sharp[k] = grey(255);
  const std::vector<glm::vec3> smooth = uniform(130);
  const ImageError es = image_error(sharp, truth, kAll, kSide, kSide);
  const ImageError em = image_error(smooth, truth, kAll, kSide, kSide);
  ASSERT_GT(es.within_one_step, em.within_one_step) << "counting pixels favours the sharp one";
  for (ImageMeasure m : kImageMeasures) {
    const std::vector<double> values{measure_value(es, m), measure_value(em, m)};
    EXPECT_EQ(ranking(values, m), (std::vector<std::size_t>{1, 0})) << to_string(m);
  }
}

TEST(ImageMeasure, SpeedErrorFrontFollowsTheMeasuresDirection) {
  const std::vector<double> times{1.0, 2.0, 3.0, 4.0};
  const std::vector<double> psnr{20.0, 19.0, 30.0, std::numeric_limits<double>::infinity()};
  EXPECT_EQ(speed_error_front(times, psnr, ImageMeasure::psnr),
            (std::vector<std::size_t>{0, 2, 3}));
  const std::vector<double> rmse{0.2, 0.3, 0.05, 0.0};
  EXPECT_EQ(speed_error_front(times, rmse, ImageMeasure::rmse),
            (std::vector<std::size_t>{0, 2, 3}));
  EXPECT_EQ(ranking(psnr, ImageMeasure::psnr), (std::vector<std::size_t>{3, 2, 0, 1}));
}

}  // namespace
