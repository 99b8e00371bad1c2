#include "texture/procedural.h"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <numbers>
#include <string>
#include <string_view>
#include <vector>

#include "texture/glyphs_5x7.h"
#include "texture/mip_pyramid.h"
#include "texture/texture_source.h"

namespace cgw {
namespace {

constexpr int kGridLineDivisor = 64;                 // line width = cell / 64, at least one texel
constexpr int kGlyphSpacingX = 1, kLineSpacing = 3;  // dots between glyphs and between lines

TextureLevel fill(int w, int h, auto pattern) {
  TextureLevel level(w, h);
  for (int j = 0; j < h; ++j) {
    for (int i = 0; i < w; ++i) level.at(i, j) = pattern(i, j);
  }
  return level;
}

glm::vec4 mix(const TextureDesc& d, double t) {
  return glm::vec4(glm::mix(d.color_b, d.color_a, static_cast<float>(t)),
                   d.alpha_b + (d.alpha_a - d.alpha_b) * static_cast<float>(t));
}

// What the page says (our own words on chapter 8), repeated to fill it.
constexpr std::string_view kPageText =
    "Texture mapping gives a surface detail that its geometry does not have. Each pixel sees a "
    "footprint on the texture; near the eye it covers part of a texel, far away it covers "
    "thousands. A mip-map keeps the texture at every power of two, and the level of detail, "
    "lambda = log2(rho), picks the level whose texels match the footprint. Trilinear filtering "
    "blends the two levels around lambda; a ripmap halves u and v apart; a summed-area table "
    "averages any rectangle from four reads. A footprint that is long and thin needs more: "
    "anisotropic filtering takes several probes along its major axis, and EWA weighs the texels "
    "inside its ellipse. Far from the eye this page turns grey; a filter that reads too few texels "
    "shows stripes and moire instead. ";

// The page's lines: kPageText broken at spaces into lines of at most `columns` characters,
// from where the previous line stopped, wrapping round to its start.
std::vector<std::string> page_lines(int lines, int columns) {
  std::vector<std::string> out;
  std::size_t at = 0;
  const auto word_at = [&](std::size_t& k) {
    const std::size_t end = kPageText.find(' ', k);
    std::string_view word = kPageText.substr(k, end - k);
    k = end + 1 >= kPageText.size() ? 0 : end + 1;
    return word;
  };
  for (int l = 0; l < lines; ++l) {
    std::string line;
    for (;;) {
      std::size_t next = at;
      const std::string_view word = word_at(next);
      const std::size_t need = line.size() + (line.empty() ? 0 : 1) + word.size();
      if (need > static_cast<std::size_t>(columns) && !line.empty()) break;
      line += (line.empty() ? "" : " ") +
              std::string(word.substr(0, static_cast<std::size_t>(columns)));
      at = next;
    }
    out.push_back(std::move(line));
  }
  return out;
}

TextureLevel text_level(const TextureDesc& d) {
  // A line is kGlyphRows dots plus spacing; `cells` lines fill the height.
  const int line_dots = kGlyphRows + kLineSpacing, glyph_dots = kGlyphColumns + kGlyphSpacingX;
  const double dot = static_cast<double>(d.height) / (d.cells * line_dots);
  const int columns = std::max(1, static_cast<int>(d.width / dot) / glyph_dots);
  const std::vector<std::string> lines = page_lines(d.cells, columns);
  return fill(d.width, d.height, [&](int i, int j) {
    const int dy = static_cast<int>(j / dot), dx = static_cast<int>(i / dot);
    const std::size_t line = static_cast<std::size_t>(dy / line_dots),
                      column = static_cast<std::size_t>(dx / glyph_dots);
    if (line >= lines.size() || column >= lines[line].size()) return mix(d, 0.0);
    const Glyph5x7* g = glyph_5x7(lines[line][column]);
    return mix(d, g && glyph_dot(*g, dy % line_dots, dx % glyph_dots) ? 1.0 : 0.0);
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
