#include "report/summary.h"

#include <algorithm>
#include <cstdio>
#include <set>

#include "report/color_bar_image.h"
#include "report/format.h"
#include "report/text_renderer.h"

namespace cgw {
namespace {

// Counters every visibility run carries (the pipeline's, plus coverage).
const std::set<std::string>& shared_counter_names() {
  static const std::set<std::string> names{
      "visibility/polygons_in",          "visibility/polygons_clipped",
      "visibility/polygons_outside",     "visibility/polygons_degenerate",
      "visibility/polygons_culled_back", "visibility/pixels_covered"};
  return names;
}

constexpr int kMargin = 10;
constexpr int kGap = 6;
constexpr Rgb8 kSheetBackground{32, 32, 36};
constexpr Rgb8 kTitleColor{255, 255, 255};
constexpr Rgb8 kTextColor{200, 200, 205};
constexpr Rgb8 kCaptionColor{150, 150, 160};

void blit(Image8& dst, const Image8& src, int x, int y) {
  for (int j = 0; j < src.height; ++j) {
    for (int i = 0; i < src.width; ++i) {
      if (x + i < dst.width && y + j < dst.height) dst.at(x + i, y + j) = src.at(i, j);
    }
  }
}

}  // namespace

std::vector<Counter> key_counters(const VisibilityRun& run) {
  std::vector<Counter> out;
  for (const Counter& c : run.frame.counters.all()) {
    if (shared_counter_names().count(c.name) == 0) out.push_back(c);
  }
  return out;
}

void print_table(std::ostream& out, const VisibilityExperiment& experiment) {
  char line[512];
  std::snprintf(line, sizeof line, "%-30s %12s %12s %14s %10s  %s\n", "algorithm", "median ms",
                "min ms", "px differing", "fraction", "counters");
  out << line;
  for (const VisibilityResult& r : experiment.results) {
    std::string counters;
    for (const Counter& c : key_counters(r.run)) {
      counters += short_counter_name(c.name) + "=" + format_value(c.value) + " ";
    }
    std::snprintf(line, sizeof line, "%-30s %12s %12s %14llu %10.6f  ", r.run.label.c_str(),
                  format_ms(r.run.time.median_ms).c_str(), format_ms(r.run.time.min_ms).c_str(),
                  static_cast<unsigned long long>(r.error.pixels_differing), r.error.fraction);
    out << line << counters << "\n";
  }
  out << "(error: pixels whose polygon id differs from the reference, " << experiment.reference_name
      << ")\n";
}

namespace {
// `line` cut to `width` pixels, "..." marking the cut (a long reference label under a tile).
std::string fitted(const TextRenderer& text, const std::string& line, int width) {
  if (text.text_width(line) <= width) return line;
  std::string cut = line;
  while (!cut.empty() && text.text_width(cut + "...") > width) cut.pop_back();
  return cut + "...";
}
}  // namespace

Image8 make_contact_sheet(const std::string& heading, const std::vector<SheetColumn>& columns) {
  const TextRenderer text;
  const int lh = text.line_height();
  int tile_w = 0, tile_h = 0;
  std::size_t max_lines = 0, panel_count = 2;
  for (const SheetColumn& c : columns) {
    tile_w = std::max({tile_w, c.image.width, text.text_width(c.title)});
    tile_h = std::max(tile_h, c.image.height);
    max_lines = std::max(max_lines, c.lines.size());
    panel_count = std::max(panel_count, 2 + c.more.size());
    for (const std::string& l : c.lines) tile_w = std::max(tile_w, text.text_width(l));
  }
  // The maps under each image, in one order: depth complexity, difference, the others.
  const auto panels_of = [](const SheetColumn& c) {
    std::vector<SheetPanel> panels{
        {c.depth_complexity_caption, c.depth_complexity, c.depth_complexity_bar},
        {c.difference_caption, c.difference, c.difference_bar}};
    panels.insert(panels.end(), c.more.begin(), c.more.end());
    return panels;
  };
  // A panel row has a bar's height where any column's map there has a bar.
  std::vector<int> bar_h(panel_count, 0);
  for (const SheetColumn& c : columns) {
    const std::vector<SheetPanel> panels = panels_of(c);
    for (std::size_t p = 0; p < panels.size(); ++p) {
      if (panels[p].bar) bar_h[p] = color_bar_height(text);
    }
  }
  const int label_h = lh * static_cast<int>(max_lines + 1) + kGap;
  const int caption_h = lh + 2;
  int column_h = tile_h + label_h;
  for (std::size_t p = 0; p < panel_count; ++p) column_h += caption_h + tile_h + bar_h[p] + kGap;
  const int n = static_cast<int>(columns.size());
  const int per_row =
      std::clamp((kMaxSheetWidth - kMargin) / std::max(1, tile_w + kMargin), 1, std::max(n, 1));
  const int rows = (n + per_row - 1) / per_row;
  const int width = std::max(2 * kMargin + per_row * tile_w + (per_row - 1) * kMargin,
                             2 * kMargin + text.text_width(heading));
  const int top = kMargin + lh + kGap;
  Image8 sheet(width, top + rows * (column_h + kMargin), kSheetBackground);
  text.draw(sheet, kMargin, kMargin, heading, kTitleColor);
  for (int k = 0; k < n; ++k) {
    const SheetColumn& c = columns[static_cast<std::size_t>(k)];
    const int x = kMargin + (k % per_row) * (tile_w + kMargin);
    const int row_top = top + (k / per_row) * (column_h + kMargin);
    int y = row_top;
    blit(sheet, c.image, x, y);
    y += tile_h + kGap / 2;
    text.draw(sheet, x, y, c.title, kTitleColor);
    y += lh;
    for (const std::string& l : c.lines) {
      text.draw(sheet, x, y, l, kTextColor);
      y += lh;
    }
    y = row_top + tile_h + label_h;
    const std::vector<SheetPanel> panels = panels_of(c);
    for (std::size_t p = 0; p < panel_count; ++p) {
      if (p < panels.size()) {
        text.draw(sheet, x, y, fitted(text, panels[p].caption, tile_w), kCaptionColor);
        blit(sheet, panels[p].image, x, y + caption_h);
        if (panels[p].bar)
          draw_color_bar(sheet, x, y + caption_h + tile_h, tile_w, *panels[p].bar, text);
      }
      y += caption_h + tile_h + bar_h[p] + kGap;
    }
  }
  return sheet;
}

}  // namespace cgw
