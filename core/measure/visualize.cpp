#include "measure/visualize.h"

#include <algorithm>
#include <array>
#include <cmath>

namespace cgw {
namespace {

constexpr Rgb8 kDifferenceColor{255, 0, 255};
constexpr float kGreyedBrightness = 0.45f;

}  // namespace

Rgb8 heat_color(double t) {
  static constexpr std::array<Rgb8, 7> kRamp{{{0, 0, 0},
                                              {20, 40, 200},
                                              {0, 190, 220},
                                              {40, 200, 60},
                                              {240, 220, 30},
                                              {230, 40, 20},
                                              {255, 255, 255}}};
  const double x = std::clamp(t, 0.0, 1.0) * (kRamp.size() - 1);
  const std::size_t k = std::min(static_cast<std::size_t>(x), kRamp.size() - 2);
  const double f = x - static_cast<double>(k);
  auto mix = [f](std::uint8_t a, std::uint8_t b) {
    return static_cast<std::uint8_t>(std::lround(a + f * (b - a)));
  };
  return {mix(kRamp[k].r, kRamp[k + 1].r), mix(kRamp[k].g, kRamp[k + 1].g),
          mix(kRamp[k].b, kRamp[k + 1].b)};
}

Image8 heat_map(const std::vector<std::uint32_t>& values, int width, int height,
                std::uint32_t max_value) {
  if (max_value == 0 && !values.empty())
    max_value = *std::max_element(values.begin(), values.end());
  Image8 image(width, height);
  for (std::size_t k = 0; k < values.size() && k < image.pixels.size(); ++k) {
    if (values[k] == 0 || max_value == 0) continue;
    // The first ramp step is reserved for 0, so a single layer is already visibly blue.
    const double t = (1.0 + 5.0 * (values[k] - 1.0) / std::max(1.0, max_value - 1.0)) / 6.0;
    image.pixels[k] = heat_color(values[k] >= max_value ? 1.0 : t);
  }
  return image;
}

Image8 difference_image(const Image8& reference, const std::vector<std::uint8_t>& mask) {
  Image8 image = reference;
  for (std::size_t k = 0; k < image.pixels.size(); ++k) {
    if (k < mask.size() && mask[k] != 0) {
      image.pixels[k] = kDifferenceColor;
      continue;
    }
    const Rgb8& p = image.pixels[k];
    const auto grey =
        static_cast<std::uint8_t>(kGreyedBrightness * (0.3f * p.r + 0.59f * p.g + 0.11f * p.b));
    image.pixels[k] = {grey, grey, grey};
  }
  return image;
}

}  // namespace cgw
