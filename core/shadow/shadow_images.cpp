#include "shadow/shadow_images.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace cgw {

Image8 depth_maps_image(const std::vector<ShadowMapView>& maps) {
  if (maps.empty()) return {};
  const int w = maps.front().width, h = maps.front().height;
  const int columns = maps.size() > 3 ? 3 : int(maps.size());
  const int rows = (int(maps.size()) + columns - 1) / columns;
  constexpr int kGap = 2;
  Image8 out(columns * w + (columns - 1) * kGap, rows * h + (rows - 1) * kGap, {40, 40, 40});
  // One grey scale over all faces, so that depths compare across them.
  float lo = std::numeric_limits<float>::infinity(), hi = 0.0f;
  for (const ShadowMapView& m : maps) {
    for (float d : m.depth) {
      if (std::isfinite(d)) lo = std::min(lo, d), hi = std::max(hi, d);
    }
  }
  const float range = hi > lo ? hi - lo : 1.0f;
  for (std::size_t f = 0; f < maps.size(); ++f) {
    const int x0 = int(f % std::size_t(columns)) * (w + kGap),
              y0 = int(f / std::size_t(columns)) * (h + kGap);
    for (int j = 0; j < h; ++j) {
      for (int i = 0; i < w; ++i) {
        const float d = maps[f].depth[std::size_t(j) * std::size_t(w) + std::size_t(i)];
        Rgb8& px = out.pixels[std::size_t(y0 + j) * std::size_t(out.width) + std::size_t(x0 + i)];
        if (!std::isfinite(d)) {
          px = {30, 50, 110};
        } else {
          const auto g = std::uint8_t(std::lround(235.0f - 200.0f * (d - lo) / range));
          px = {g, g, g};
        }
      }
    }
  }
  return out;
}

Image8 shadow_error_image(const Image8& frame, const std::vector<std::uint8_t>& kind) {
  Image8 out = frame;
  for (std::size_t k = 0; k < out.pixels.size() && k < kind.size(); ++k) {
    Rgb8& p = out.pixels[k];
    const auto grey = std::uint8_t((int(p.r) + int(p.g) + int(p.b)) / 6 + 40);
    switch (kind[k]) {
      case 0:
        p = {grey, grey, grey};
        break;
      case 1:
        p = {230, 30, 30};
        break;  // acne
      case 2:
        p = {40, 90, 240};
        break;  // leak
      case 4:
        p = {240, 210, 30};
        break;  // aliasing
      default:
        p = {220, 40, 220};
        break;  // more than one kind (several lights)
    }
  }
  return out;
}

}  // namespace cgw
