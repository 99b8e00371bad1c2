#include "texture/procedural.h"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <numbers>

#include "texture/mip_pyramid.h"
#include "texture/texture_source.h"

namespace cgw {
namespace {

constexpr int kGridLineDivisor = 64;  // line width = cell / 64, at least one texel
constexpr int kGlyphW = 5, kGlyphH = 7;
constexpr int kGlyphSpacingX = 1, kLineSpacing = 3;

std::uint32_t hash(std::uint32_t x) {
  x ^= x >> 16;
  x *= 0x7feb352dU;
  x ^= x >> 15;
  x *= 0x846ca68bU;
  x ^= x >> 16;
  return x;
}

TextureLevel fill(int w, int h, auto pattern) {
  TextureLevel level(w, h);
  for (int j = 0; j < h; ++j) {
    for (int i = 0; i < w; ++i) level.at(i, j) = pattern(i, j);
  }
  return level;
}

glm::vec4 mix(const TextureDesc& d, double t) {
  return glm::vec4(glm::mix(d.color_b, d.color_a, static_cast<float>(t)), 1.0f);
}

TextureLevel text_level(const TextureDesc& d) {
  // A line is kGlyphH dots plus spacing; `cells` lines fill the height.
  const int line_dots = kGlyphH + kLineSpacing;
  const double dot = static_cast<double>(d.height) / (d.cells * line_dots);
  return fill(d.width, d.height, [&](int i, int j) {
    const int dy = static_cast<int>(j / dot), dx = static_cast<int>(i / dot);
    const int line = dy / line_dots, row = dy % line_dots;
    const int glyph = dx / (kGlyphW + kGlyphSpacingX), col = dx % (kGlyphW + kGlyphSpacingX);
    if (row >= kGlyphH || col >= kGlyphW) return mix(d, 0.0);
    const std::uint32_t g = hash(static_cast<std::uint32_t>(line * 7919 + glyph));
    if (g % 6 == 0) return mix(d, 0.0);  // a space between words
    const bool ink = (hash(g + static_cast<std::uint32_t>(row * kGlyphW + col)) & 3U) != 0;
    return mix(d, ink ? 1.0 : 0.0);
  });
}

}  // namespace

std::vector<TextureLevel> procedural_levels(const TextureDesc& d) {
  const int w = d.width, h = d.height;
  switch (d.procedural) {
    case ProceduralKind::checker:
      return {fill(w, h, [&](int i, int j) {
        const int ci = static_cast<int>(static_cast<long>(i) * d.cells / w);
        const int cj = static_cast<int>(static_cast<long>(j) * d.cells / h);
        return mix(d, (ci + cj) % 2 == 0 ? 1.0 : 0.0);
      })};
    case ProceduralKind::grid: {
      const int line = std::max(1, w / (d.cells * kGridLineDivisor));
      return {fill(w, h, [&](int i, int j) {
        const bool on = (static_cast<long>(i) * d.cells) % w < static_cast<long>(line) * d.cells ||
                        (static_cast<long>(j) * d.cells) % h < static_cast<long>(line) * d.cells;
        return mix(d, on ? 1.0 : 0.0);
      })};
    }
    case ProceduralKind::zone_plate:
      return {fill(w, h, [&](int i, int j) {
        const double x = i + 0.5 - w / 2.0, y = j + 0.5 - h / 2.0;
        return mix(d, 0.5 + 0.5 * std::cos(std::numbers::pi * (x * x + y * y) / std::max(w, h)));
      })};
    case ProceduralKind::text:
      return {text_level(d)};
    case ProceduralKind::mip_levels: {
      std::vector<TextureLevel> levels;
      int lw = w, lh = h;
      for (int k = 0;; ++k) {
        levels.emplace_back(lw, lh, mip_level_color(k));
        if (lw == 1 && lh == 1) break;
        lw = next_level_side(lw);
        lh = next_level_side(lh);
      }
      return levels;
    }
    case ProceduralKind::none:
      break;
  }
  return {};
}

}  // namespace cgw
