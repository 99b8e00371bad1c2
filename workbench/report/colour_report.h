// The pictures of `workbench colour` (chapter 8, 颜色模型):
//   weber_ramp.png: the n + 1 grey levels of Weber's law, Y_i = Y0^((n-i)/n), as bars, above the
//     same number of levels spaced linearly from Y0 to 1 (color/weber_ramp.h);
//   models.png: a hue sweep, then one row per colour model with its three channels as grey
//     images, each channel's range stretched to black..white (color/color_model.h).
// The layouts are fixed sizes, so a test can find each bar and each tile.
#pragma once

#include "io/image.h"
#include "report/text_renderer.h"

namespace cgw {

struct WeberRampLayout {
  static constexpr int kMargin = 8;
  static constexpr int kCaptionHeight = 20;  // a line of text above each ramp
  static constexpr int kBarWidth = 32;
  static constexpr int kBarHeight = 96;
  int levels = 16;  // n; there are n + 1 bars

  int width() const { return 2 * kMargin + (levels + 1) * kBarWidth; }
  int height() const { return 2 * kMargin + 2 * (kCaptionHeight + kBarHeight); }
  int bar_left(int i) const { return kMargin + i * kBarWidth; }
  int weber_top() const { return kMargin + kCaptionHeight; }
  int linear_top() const { return weber_top() + kBarHeight + kCaptionHeight; }
};

// Luminances are linear light; each bar is written sRGB-encoded, so a display shows Y_i.
Image8 weber_ramp_image(int levels, double y0, const TextRenderer& text);

struct ColorModelsLayout {
  static constexpr int kMargin = 8;
  static constexpr int kCaptionHeight = 20;  // above each tile
  static constexpr int kLabelWidth = 48;     // the model's name, left of its row
  static constexpr int kGap = 8;
  static constexpr int kTileWidth = 240;   // hue 0..360 across
  static constexpr int kTileHeight = 120;  // white -> full colour -> black down
  static constexpr int kRows = 6;          // the sweep, then one row per model

  static constexpr int width() { return 2 * kMargin + kLabelWidth + 3 * kTileWidth + 2 * kGap; }
  static constexpr int height() {
    return 2 * kMargin + kRows * (kCaptionHeight + kTileHeight) + (kRows - 1) * kGap;
  }
  static constexpr int tile_left(int column) {
    return kMargin + kLabelWidth + column * (kTileWidth + kGap);
  }
  static constexpr int tile_top(int row) {
    return kMargin + row * (kCaptionHeight + kTileHeight + kGap) + kCaptionHeight;
  }
};

// The sweep itself: hue across from 0 at column 0; down the rows, saturation rising from 0 (row 0,
// white) to 1 (row height / 2, the pure hues) at value 1, then value falling towards 0 at
// saturation 1.
Image8 hue_sweep_image(int width, int height);
Image8 color_models_image(const TextRenderer& text);

}  // namespace cgw
