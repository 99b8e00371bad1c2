#include "report/color_bar_image.h"

#include <algorithm>
#include <string>
#include <utility>
#include <vector>

namespace cgw {
namespace {

constexpr int kStripHeight = 12;
constexpr int kTickLength = 3;
constexpr int kPad = 4;
constexpr int kLabelGap = 6;             // between two labels
constexpr Rgb8 kBackground{32, 32, 36};  // the contact sheets'
constexpr Rgb8 kTitleColor{200, 200, 205};
constexpr Rgb8 kTickColor{235, 235, 240};
constexpr Rgb8 kFrameColor{110, 110, 118};

// The text cut to `width`, ".." marking the cut.
std::string fitted(const std::string& title, int width, const TextRenderer& text) {
  if (text.text_width(title) <= width) return title;
  std::string cut = title;
  while (!cut.empty() && text.text_width(cut + "..") > width) cut.pop_back();
  return cut + "..";
}

}  // namespace

int color_bar_height(const TextRenderer& text) {
  return kPad + text.line_height() + kStripHeight + kTickLength + text.line_height() + kPad;
}

void draw_color_bar(Image8& image, int x, int y, int width, const ColorBar& bar,
                    const TextRenderer& text) {
  const auto put = [&](int i, int j, Rgb8 c) {
    if (i >= 0 && j >= 0 && i < image.width && j < image.height) image.at(i, j) = c;
  };
  int top = y + kPad;
  text.draw(image, x, top, fitted(bar.title, width, text), kTitleColor);
  top += text.line_height();
  const int n = static_cast<int>(bar.colors.size());
  for (int i = 0; i < width && n > 0; ++i) {
    const Rgb8 c =
        bar.colors[static_cast<std::size_t>(std::min(n - 1, i * n / std::max(width, 1)))];
    for (int j = 0; j < kStripHeight; ++j) put(x + i, top + j, c);
  }
  for (int i = -1; i <= width; ++i)
    put(x + i, top - 1, kFrameColor), put(x + i, top + kStripHeight, kFrameColor);
  for (int j = -1; j <= kStripHeight; ++j)
    put(x - 1, top + j, kFrameColor), put(x + width, top + j, kFrameColor);
  const int tick_top = top + kStripHeight + 1;
  // The ends first: a label in between that would overlap one already drawn is left out.
  std::vector<const ColorBar::Tick*> order;
  for (const ColorBar::Tick& t : bar.ticks) order.push_back(&t);
  if (order.size() > 2) std::swap(order[1], order.back());
  std::vector<std::pair<int, int>> drawn;
  for (const ColorBar::Tick* t : order) {
    const int at = x + static_cast<int>(t->position * (width - 1) + 0.5);
    for (int j = 0; j < kTickLength; ++j) put(at, tick_top + j, kTickColor);
    const int w = text.text_width(t->label);
    const int left = std::clamp(at - w / 2, x, std::max(x, x + width - w));
    const bool overlaps = std::any_of(drawn.begin(), drawn.end(), [&](const auto& d) {
      return left < d.second + kLabelGap && d.first < left + w + kLabelGap;
    });
    if (overlaps) continue;
    text.draw(image, left, tick_top + kTickLength, t->label, kTickColor);
    drawn.push_back({left, left + w});
  }
}

Image8 with_color_bar(const Image8& map, const ColorBar& bar) {
  const TextRenderer text;
  const int width = std::max({map.width, kMinColorBarWidth});
  Image8 out(width, map.height + color_bar_height(text), kBackground);
  for (int j = 0; j < map.height; ++j) {
    for (int i = 0; i < map.width; ++i) out.at(i, j) = map.at(i, j);
  }
  // Inset so that the end labels and the frame stay inside the image.
  draw_color_bar(out, kPad, map.height, width - 2 * kPad, bar, text);
  return out;
}

}  // namespace cgw
