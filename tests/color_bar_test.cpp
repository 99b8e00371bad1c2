// Heat maps and their colour bars: a log scale that tells 1 texel fetch from 8 and from 500 when
// one map holds them all, bars whose ticks sit where the map puts those values, the signed
// (diverging) error map, and contact sheets that wrap into rows with a bar under each map.
#include <gtest/gtest.h>

#include <algorithm>
#include <cstdlib>
#include <set>

#include "measure/visualize.h"
#include "report/color_bar_image.h"
#include "report/summary.h"

namespace {

using namespace cgw;

std::uint32_t pack(const Rgb8& c) {
  return (std::uint32_t(c.r) << 16) | (std::uint32_t(c.g) << 8) | std::uint32_t(c.b);
}

int distance(const Rgb8& a, const Rgb8& b) {
  return std::abs(a.r - b.r) + std::abs(a.g - b.g) + std::abs(a.b - b.b);
}

const ColorBar::Tick* tick(const ColorBar& bar, const std::string& label) {
  for (const ColorBar::Tick& t : bar.ticks) {
    if (t.label == label) return &t;
  }
  return nullptr;
}

TEST(HeatMap, LogScaleSeparatesCountsThatALinearScaleLumpsTogether) {
  // Texel fetches per pixel of nearest (1), trilinear (8), aniso (64) and EWA (512) on one scale.
  const std::vector<std::uint32_t> counts{1, 8, 64, 512};
  const Image8 linear = heat_map(counts, 4, 1, 512);
  const Image8 log = heat_map(counts, 4, 1, 512, true);
  EXPECT_LT(distance(linear.pixels[0], linear.pixels[1]), 40) << "1 and 8 of 512: nearly one blue";
  EXPECT_GT(distance(log.pixels[0], log.pixels[1]), 150) << "on the log scale, far apart";
  std::set<std::uint32_t> distinct;
  for (const Rgb8& c : log.pixels) distinct.insert(pack(c));
  EXPECT_EQ(distinct.size(), 4u);
  // Equal ratios, equal steps along the ramp.
  const double p1 = heat_position(1, 512, true), p8 = heat_position(8, 512, true),
               p64 = heat_position(64, 512, true);
  EXPECT_NEAR(p8 - p1, p64 - p8, 1e-12);
  EXPECT_EQ(heat_position(0, 512, true), 0.0);
  EXPECT_EQ(heat_position(512, 512, true), 1.0);
  EXPECT_EQ(pack(heat_map({0}, 1, 1, 512, true).pixels[0]), 0u) << "0 stays black";
}

TEST(HeatMap, BarTicksSitWhereTheMapPutsTheirValues) {
  const ColorBar bar = heat_color_bar("depth complexity", 9, HeatAxis{"polygons per pixel"});
  EXPECT_EQ(bar.title, "depth complexity (polygons per pixel)");
  ASSERT_NE(tick(bar, "0"), nullptr);
  ASSERT_NE(tick(bar, "9"), nullptr);
  ASSERT_NE(tick(bar, "1"), nullptr);
  EXPECT_EQ(tick(bar, "0")->position, 0.0);
  EXPECT_EQ(tick(bar, "9")->position, 1.0);
  for (const std::uint32_t v : {1u, 2u, 4u, 6u, 8u}) {
    const ColorBar::Tick* t = tick(bar, std::to_string(v));
    ASSERT_NE(t, nullptr) << v;
    EXPECT_NEAR(t->position, heat_position(v, 9), 1e-12) << v;
  }
  EXPECT_TRUE(std::is_sorted(bar.ticks.begin(), bar.ticks.end(),
                             [](const auto& a, const auto& b) { return a.position < b.position; }));
  // The bar's colour at a tick is the map's colour of that value.
  const std::size_t at = std::min(
      bar.colors.size() - 1, std::size_t(tick(bar, "9")->position * double(bar.colors.size())));
  EXPECT_LE(distance(bar.colors[at], heat_map({9}, 1, 1, 9).pixels[0]), 24);
  EXPECT_EQ(pack(bar.colors.front()), 0u) << "0 is black";
}

TEST(HeatMap, LogBarHasDecadesAndLevelOfDetailBarIsLabelledInLevels) {
  const ColorBar fetches = heat_color_bar("texel fetches", 700, HeatAxis{"texels per pixel", true});
  EXPECT_NE(fetches.title.find("log scale"), std::string::npos);
  ASSERT_NE(tick(fetches, "10"), nullptr);
  ASSERT_NE(tick(fetches, "100"), nullptr);
  EXPECT_NEAR(tick(fetches, "10")->position, heat_position(10, 700, true), 1e-12);
  EXPECT_NE(tick(fetches, "700"), nullptr);
  // Codes 1 + 10 lambda: code 1 is level 0, code 41 level 4, 0 is untextured.
  const ColorBar lod = heat_color_bar("level of detail", 41, HeatAxis{"lambda", false, 1.0, 0.1});
  EXPECT_NE(tick(lod, "none"), nullptr);
  ASSERT_NE(tick(lod, "4"), nullptr);
  EXPECT_EQ(tick(lod, "4")->position, 1.0);
  ASSERT_NE(tick(lod, "0"), nullptr);
  EXPECT_NEAR(tick(lod, "0")->position, heat_position(1, 41), 1e-12);
  if (const ColorBar::Tick* two = tick(lod, "2")) {
    EXPECT_NEAR(two->position, heat_position(21, 41), 1e-12);
  }
}

TEST(SignedErrorMap, BlueBelowRedAboveAndSmallErrorsLeaveTheImage) {
  const Rgb8 neg = diverging_color(-1.0), pos = diverging_color(1.0), zero = diverging_color(0.0);
  EXPECT_GT(neg.b, neg.r);
  EXPECT_GT(pos.r, pos.b);
  EXPECT_LT(zero.r + zero.g + zero.b, 150) << "dark at zero";
  const Rgb8 half_neg = diverging_color(-0.5), half_pos = diverging_color(0.5);
  EXPECT_GT(half_neg.b, half_neg.r);
  EXPECT_GT(half_pos.r, half_pos.b);
  const Image8 under(4, 1, Rgb8{200, 200, 200});
  const std::vector<float> errors{-0.25f, 0.25f, 0.001f, 0.25f};
  const std::vector<std::uint8_t> mask{1, 1, 1, 0};
  const Image8 map = signed_error_map(errors, 0.25, 1.0 / 255.0, under, mask);
  EXPECT_EQ(pack(map.pixels[0]), pack(neg));
  EXPECT_EQ(pack(map.pixels[1]), pack(pos));
  EXPECT_EQ(pack(map.pixels[2]), pack(Rgb8{50, 50, 50})) << "within the threshold: image, dimmed";
  EXPECT_EQ(pack(map.pixels[3]), pack(Rgb8{50, 50, 50})) << "not measured: image, dimmed";
  const ColorBar bar = diverging_color_bar("luma", 0.25);
  ASSERT_NE(tick(bar, "0"), nullptr);
  EXPECT_EQ(tick(bar, "0")->position, 0.5);
  EXPECT_NE(tick(bar, "-0.25"), nullptr);
  EXPECT_NE(tick(bar, "+0.25"), nullptr);
  EXPECT_DOUBLE_EQ(round_full_scale(0.13, 0.0), 0.2);
  EXPECT_DOUBLE_EQ(round_full_scale(0.001, 4.0 / 255.0), 0.02);
}

TEST(ColorBarImage, APngMapGetsItsBarUnderIt) {
  const Image8 map = heat_map({0, 1, 2, 3}, 2, 2, 3);
  const ColorBar bar = heat_color_bar("count", 3, HeatAxis{});
  const Image8 out = with_color_bar(map, bar);
  const TextRenderer text;
  EXPECT_EQ(out.width, kMinColorBarWidth);
  EXPECT_EQ(out.height, map.height + color_bar_height(text));
  EXPECT_EQ(pack(out.at(1, 1)), pack(map.at(1, 1)));
  // The strip's colours are in the bar's rows: its white end at the right.
  std::set<std::uint32_t> seen;
  for (int y = map.height; y < out.height; ++y) {
    for (int x = 0; x < out.width; ++x) seen.insert(pack(out.at(x, y)));
  }
  EXPECT_EQ(seen.count(pack(bar.colors.back())), 1u);
  EXPECT_EQ(seen.count(pack(bar.colors[bar.colors.size() / 2])), 1u);
}

TEST(ContactSheet, WrapsIntoRowsAndKeepsABarUnderEachMap) {
  std::vector<SheetColumn> columns(11);
  for (SheetColumn& c : columns) {
    c.title = "filter";
    c.image = Image8(320, 240, Rgb8{90, 90, 90});
    c.depth_complexity = heat_map(std::vector<std::uint32_t>(320 * 240, 2), 320, 240, 4);
    c.depth_complexity_bar = heat_color_bar("n", 4, HeatAxis{});
    c.difference = Image8(320, 240);
    c.more.push_back({"level of detail", Image8(320, 240, Rgb8{1, 2, 3}), std::nullopt});
  }
  const Image8 sheet = make_contact_sheet("heading", columns);
  EXPECT_LE(sheet.width, kMaxSheetWidth);
  const int per_row = (kMaxSheetWidth - 10) / (320 + 10);
  const int rows = (11 + per_row - 1) / per_row;
  EXPECT_GE(rows, 3);
  // Each column: its image and three maps (one with a bar) under it, in each row.
  EXPECT_GT(sheet.height, rows * 4 * 240);
  std::size_t lod = 0, bar_white = 0;
  for (const Rgb8& p : sheet.pixels) {
    lod += pack(p) == pack(Rgb8{1, 2, 3});
    bar_white += pack(p) == pack(columns[0].depth_complexity_bar->colors.back());
  }
  EXPECT_EQ(lod, 11u * 320 * 240) << "every level-of-detail map, whole";
  EXPECT_GT(bar_white, 11u) << "a bar under every column's heat map";
}

}  // namespace
