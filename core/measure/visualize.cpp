#include "measure/visualize.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>

namespace cgw {
namespace {

constexpr Rgb8 kDifferenceColor{255, 0, 255};
constexpr float kGreyedBrightness = 0.45f;
constexpr double kFirstCount = 1.0 / 6.0;  // the ramp's first step is black, for 0
constexpr int kBarSamples = 96;
constexpr int kTicksWanted = 4;               // intervals between round ticks, about
constexpr double kMinTickGap = 0.09;          // of the bar: closer round ticks are left out
constexpr int kDimDivisor = 4;                // under a signed map: the image at a quarter
constexpr double kThresholdTolerance = 1e-6;  // far below an 8-bit step (0.0039)
constexpr double kWholeLabelLimit = 1e6;      // whole labels up to this are printed in full

// Dark at zero, light blue and light red at the ends, like the dark-centred diverging maps of
// F. Crameri's Scientific colour maps ("berlin"): on a dark window and a dark contact sheet the
// errors too small to matter stay dark and the large ones are the brightest, as on the heat maps,
// while the hue gives the sign.
constexpr std::array<Rgb8, 5> kDiverging{
    {{150, 200, 255}, {40, 110, 235}, {32, 32, 32}, {225, 45, 35}, {255, 200, 150}}};

std::string number_label(double v) {
  char text[32];
  if (std::abs(v) < 1e-12) v = 0.0;
  // Whole counts in full (1050 texels, not 1.05e+03); other values to three digits.
  if (v == std::round(v) && std::abs(v) < kWholeLabelLimit) {
    std::snprintf(text, sizeof text, "%.0f", v);
  } else {
    std::snprintf(text, sizeof text, "%.3g", v);
  }
  return text;
}

// 1, 2 or 5 times a power of ten, near span / kTicksWanted and at least `least`.
double round_step(double span, double least) {
  const double raw = std::max(span / kTicksWanted, least);
  const double p = std::pow(10.0, std::floor(std::log10(raw)));
  for (const double m : {1.0, 2.0, 5.0, 10.0}) {
    if (m * p >= raw * (1.0 - 1e-9)) return m * p;
  }
  return 10.0 * p;
}

// Adds a tick unless one already lies closer than kMinTickGap (the ends are added first).
void add_tick(ColorBar& bar, double position, const std::string& label) {
  for (const ColorBar::Tick& t : bar.ticks) {
    if (std::abs(t.position - position) < kMinTickGap) return;
  }
  bar.ticks.push_back({std::clamp(position, 0.0, 1.0), label});
}

void sort_ticks(ColorBar& bar) {
  std::sort(
      bar.ticks.begin(), bar.ticks.end(),
      [](const ColorBar::Tick& a, const ColorBar::Tick& b) { return a.position < b.position; });
}

Rgb8 dimmed(const Rgb8& p) {
  return {static_cast<std::uint8_t>(p.r / kDimDivisor),
          static_cast<std::uint8_t>(p.g / kDimDivisor),
          static_cast<std::uint8_t>(p.b / kDimDivisor)};
}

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

double heat_position(std::uint32_t value, std::uint32_t max_value, bool log) {
  if (value == 0 || max_value == 0) return 0.0;
  if (value >= max_value) return 1.0;
  // The first ramp step is reserved for 0, so a single layer is already visibly blue.
  const double along = log ? std::log(double(value)) / std::log(double(max_value))
                           : (value - 1.0) / std::max(1.0, max_value - 1.0);
  return kFirstCount + (1.0 - kFirstCount) * along;
}

Image8 heat_map(const std::vector<std::uint32_t>& values, int width, int height,
                std::uint32_t max_value, bool log) {
  if (max_value == 0 && !values.empty())
    max_value = *std::max_element(values.begin(), values.end());
  Image8 image(width, height);
  for (std::size_t k = 0; k < values.size() && k < image.pixels.size(); ++k) {
    if (values[k] == 0 || max_value == 0) continue;
    image.pixels[k] = heat_color(heat_position(values[k], max_value, log));
  }
  return image;
}

ColorBar heat_color_bar(const std::string& name, std::uint32_t max_value, const HeatAxis& axis) {
  ColorBar bar;
  bar.title =
      name + (axis.unit.empty() ? "" : " (" + axis.unit + ")") + (axis.log ? ", log scale" : "");
  for (int k = 0; k < kBarSamples; ++k) {
    const double p = (k + 0.5) / kBarSamples;
    bar.colors.push_back(p < kFirstCount ? Rgb8{} : heat_color(p));
  }
  const auto label_of = [&](double count) { return (count - axis.offset) * axis.step; };
  bar.ticks.push_back({0.0, axis.offset > 0.0 ? "none" : "0"});
  if (max_value == 0) return bar;
  // Where a count (not only a whole one) lies, as heat_position() places whole counts.
  const auto position_of = [&](double count) {
    if (max_value <= 1) return 1.0;
    const double along = axis.log ? std::log(count) / std::log(double(max_value))
                                  : (count - 1.0) / (max_value - 1.0);
    return kFirstCount + (1.0 - kFirstCount) * along;
  };
  bar.ticks.push_back({1.0, number_label(label_of(max_value))});
  if (max_value > 1) bar.ticks.push_back({kFirstCount, number_label(label_of(1.0))});
  if (axis.log) {
    for (double count = 10.0; count < max_value; count *= 10.0)
      add_tick(bar, position_of(count), number_label(label_of(count)));
  } else {
    const double lo = label_of(1.0), hi = label_of(max_value);
    const double step = round_step(hi - lo, std::abs(axis.step));
    for (double l = std::ceil(lo / step) * step; l < hi; l += step)
      add_tick(bar, position_of(l / axis.step + axis.offset), number_label(l));
  }
  sort_ticks(bar);
  return bar;
}

ColorBar ramp_color_bar(const std::string& title, double full_scale, double ramp_start) {
  ColorBar bar;
  bar.title = title;
  for (int k = 0; k < kBarSamples; ++k)
    bar.colors.push_back(heat_color(ramp_start + (1.0 - ramp_start) * (k + 0.5) / kBarSamples));
  bar.ticks.push_back({0.0, "0"});
  bar.ticks.push_back({1.0, number_label(full_scale)});
  if (full_scale > 0.0) {
    const double step = round_step(full_scale, 0.0);
    for (double v = step; v < full_scale; v += step) add_tick(bar, v / full_scale, number_label(v));
  }
  sort_ticks(bar);
  return bar;
}

Rgb8 diverging_color(double t) {
  const double x = (std::clamp(t, -1.0, 1.0) + 1.0) / 2.0 * double(kDiverging.size() - 1);
  const std::size_t k = std::min(static_cast<std::size_t>(x), kDiverging.size() - 2);
  const double f = x - static_cast<double>(k);
  auto mix = [f](std::uint8_t a, std::uint8_t b) {
    return static_cast<std::uint8_t>(std::lround(a + f * (b - a)));
  };
  return {mix(kDiverging[k].r, kDiverging[k + 1].r), mix(kDiverging[k].g, kDiverging[k + 1].g),
          mix(kDiverging[k].b, kDiverging[k + 1].b)};
}

ColorBar diverging_color_bar(const std::string& title, double full_scale) {
  ColorBar bar;
  bar.title = title;
  for (int k = 0; k < kBarSamples; ++k)
    bar.colors.push_back(diverging_color(2.0 * (k + 0.5) / kBarSamples - 1.0));
  bar.ticks.push_back({0.0, number_label(-full_scale)});
  bar.ticks.push_back({1.0, "+" + number_label(full_scale)});
  bar.ticks.push_back({0.5, "0"});
  if (full_scale > 0.0) {
    const double step = round_step(full_scale, 0.0);
    for (double v = step; v < full_scale; v += step) {
      add_tick(bar, 0.5 + 0.5 * v / full_scale, "+" + number_label(v));
      add_tick(bar, 0.5 - 0.5 * v / full_scale, number_label(-v));
    }
  }
  sort_ticks(bar);
  return bar;
}

bool beyond_threshold(float error, double threshold) {
  return std::abs(static_cast<double>(error)) > threshold + kThresholdTolerance;
}

Image8 signed_error_map(const std::vector<float>& errors, double full_scale, double threshold,
                        const Image8& under, const std::vector<std::uint8_t>& mask) {
  Image8 image(under.width, under.height);
  const double scale = full_scale > 0.0 ? full_scale : 1.0;
  for (std::size_t k = 0; k < image.pixels.size(); ++k) {
    const bool measured = k < errors.size() && (mask.empty() || (k < mask.size() && mask[k]));
    if (measured && beyond_threshold(errors[k], threshold)) {
      image.pixels[k] = diverging_color(errors[k] / scale);
    } else {
      image.pixels[k] = dimmed(under.pixels[k]);
    }
  }
  return image;
}

double round_full_scale(double largest, double floor) {
  const double v = std::max(largest, floor);
  if (!(v > 0.0) || !std::isfinite(v)) return 1.0;
  const double p = std::pow(10.0, std::floor(std::log10(v)));
  for (const double m : {1.0, 2.0, 5.0}) {
    if (m * p >= v * (1.0 - 1e-9)) return m * p;
  }
  return 10.0 * p;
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
