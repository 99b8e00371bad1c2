#include "report/colour_report.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <string>

#include "color/color_model.h"
#include "color/hsv.h"
#include "color/hue.h"
#include "color/weber_ramp.h"
#include "report/format.h"

namespace cgw {
namespace {

constexpr Rgb8 kRampBackground{0, 0, 0};
constexpr Rgb8 kSheetBackground{64, 64, 64};
constexpr Rgb8 kTextColor{255, 255, 255};
constexpr double kCodes = 255.0;

// A line of text centred vertically in a caption band whose top is y.
void caption(Image8& image, const TextRenderer& text, int x, int y, int band,
             const std::string& line) {
  text.draw(image, x, y + (band - text.line_height()) / 2, line, kTextColor);
}

void fill(Image8& image, int x0, int y0, int w, int h, Rgb8 c) {
  for (int j = y0; j < y0 + h; ++j) {
    for (int i = x0; i < x0 + w; ++i) image.at(i, j) = c;
  }
}

std::uint8_t grey_code(double v, const ChannelRange& range) {
  const double t = (v - range.min) / (range.max - range.min);
  return static_cast<std::uint8_t>(std::lround(std::clamp(t, 0.0, 1.0) * kCodes));
}

glm::dvec3 device_rgb(Rgb8 c) { return glm::dvec3(c.r, c.g, c.b) / kCodes; }

Rgb8 to_rgb8(const glm::dvec3& c) {
  auto code = [](double v) {
    return static_cast<std::uint8_t>(std::lround(std::clamp(v, 0.0, 1.0) * kCodes));
  };
  return {code(c.r), code(c.g), code(c.b)};
}

}  // namespace

Image8 weber_ramp_image(int levels, double y0, const TextRenderer& text) {
  using L = WeberRampLayout;
  const L layout{.levels = levels};
  Image8 image(layout.width(), layout.height(), kRampBackground);
  const std::vector<double> weber = weber_levels(levels, y0), linear = linear_levels(levels, y0);
  char y[32];
  std::snprintf(y, sizeof y, "%g", y0);
  const std::string n = std::to_string(levels);
  caption(image, text, L::kMargin, L::kMargin, L::kCaptionHeight,
          "Weber: Y_i = Y0^((n-i)/n), n = " + n + ", Y0 = " + std::string(y) + " (equal ratios)");
  caption(image, text, L::kMargin, layout.weber_top() + L::kBarHeight, L::kCaptionHeight,
          "linear: Y_i = Y0 + (1-Y0) i/n (equal differences)");
  for (int i = 0; i <= levels; ++i) {
    const std::uint8_t w = linear_to_srgb8(static_cast<float>(weber[std::size_t(i)]));
    const std::uint8_t l = linear_to_srgb8(static_cast<float>(linear[std::size_t(i)]));
    fill(image, layout.bar_left(i), layout.weber_top(), L::kBarWidth, L::kBarHeight, {w, w, w});
    fill(image, layout.bar_left(i), layout.linear_top(), L::kBarWidth, L::kBarHeight, {l, l, l});
  }
  return image;
}

Image8 hue_sweep_image(int width, int height) {
  Image8 image(width, height);
  for (int j = 0; j < height; ++j) {
    const double t = static_cast<double>(j) / height;  // row 0 white, row height/2 full colour
    const double s = std::min(1.0, 2.0 * t), v = std::min(1.0, 2.0 * (1.0 - t));
    for (int i = 0; i < width; ++i) {
      const double h = kHueTurn * i / width;  // column 0 pure red
      image.at(i, j) = to_rgb8(hsv_to_rgb({h, s, v}));
    }
  }
  return image;
}

Image8 color_models_image(const TextRenderer& text) {
  using L = ColorModelsLayout;
  Image8 image(L::width(), L::height(), kSheetBackground);
  const Image8 sweep = hue_sweep_image(L::kTileWidth, L::kTileHeight);
  auto paste = [&image](const Image8& tile, int x0, int y0) {
    for (int j = 0; j < tile.height; ++j) {
      for (int i = 0; i < tile.width; ++i) image.at(x0 + i, y0 + j) = tile.at(i, j);
    }
  };
  caption(image, text, L::tile_left(0), L::tile_top(0) - L::kCaptionHeight, L::kCaptionHeight,
          "hue sweep: H 0..360 across, S up then V down");
  paste(sweep, L::tile_left(0), L::tile_top(0));
  caption(image, text, L::tile_left(1), L::tile_top(0), L::kCaptionHeight,
          "below, each model's channels of it:");
  caption(image, text, L::tile_left(1), L::tile_top(0) + L::kCaptionHeight, L::kCaptionHeight,
          "the channel's range, min black .. max white");
  caption(image, text, L::tile_left(1), L::tile_top(0) + 2 * L::kCaptionHeight, L::kCaptionHeight,
          "(a grey has no hue: H = 0 there)");
  int row = 1;
  for (const ColorModelInfo& m : color_models()) {
    const int top = L::tile_top(row);
    caption(image, text, L::kMargin, top, L::kTileHeight, std::string(to_string(m.model)));
    for (int c = 0; c < 3; ++c) {
      const ChannelRange& r = m.ranges[std::size_t(c)];
      caption(image, text, L::tile_left(c), top - L::kCaptionHeight, L::kCaptionHeight,
              std::string(m.channels[std::size_t(c)]) + "  " + format_value(r.min) + " .. " +
                  format_value(r.max));
    }
    for (int j = 0; j < L::kTileHeight; ++j) {
      for (int i = 0; i < L::kTileWidth; ++i) {
        // The colour as stored in 8 bits is what is decomposed.
        const glm::dvec3 channels = m.from_rgb(device_rgb(sweep.at(i, j)));
        for (int c = 0; c < 3; ++c) {
          const std::uint8_t g = grey_code(channels[c], m.ranges[std::size_t(c)]);
          image.at(L::tile_left(c) + i, top + j) = {g, g, g};
        }
      }
    }
    ++row;
  }
  return image;
}

}  // namespace cgw
