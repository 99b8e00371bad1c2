// The colour bars and the ranking measure as a user meets them: the PNGs of texture, compare and
// render carry the bar under each heat map, the texture contact sheet wraps into rows and holds
// the level-of-detail maps, `texture --rank-by` orders its table by the measure named, and the
// window draws the bar under a heat view.
#include <gtest/gtest.h>

#include <algorithm>
#include <cctype>
#include <filesystem>
#include <set>
#include <sstream>
#include <string>
#include <vector>

#include "io/image_io.h"
#include "measure/visualize.h"
#include "report/color_bar_image.h"
#include "report/summary.h"
#include "scene/scene_loader.h"
#include "texture/textured_render.h"
#include "workbench_runner.h"

namespace {

namespace fs = std::filesystem;
using namespace cgw;
using cgw::test::Outcome;
using cgw::test::run_workbench;
using cgw::test::shipped_scene;

class ColourBarCli : public cgw::test::WorkbenchTest {};

std::uint32_t pack(const Rgb8& c) {
  return (std::uint32_t(c.r) << 16) | (std::uint32_t(c.g) << 8) | std::uint32_t(c.b);
}

// How many of the bar's colours the image holds (a drawn bar holds nearly all of them).
std::size_t bar_colours_in(const Image8& image, const ColorBar& bar) {
  std::set<std::uint32_t> in;
  for (const Rgb8& p : image.pixels) in.insert(pack(p));
  std::set<std::uint32_t> wanted;
  for (const Rgb8& c : bar.colors) wanted.insert(pack(c));
  return static_cast<std::size_t>(std::count_if(wanted.begin(), wanted.end(),
                                                [&](std::uint32_t c) { return in.count(c) != 0; }));
}

// Whether `block` lies somewhere in `image`, pixel for pixel.
bool contains(const Image8& image, const Image8& block) {
  for (int y = 0; y + block.height <= image.height; ++y) {
    for (int x = 0; x + block.width <= image.width; ++x) {
      bool same = true;
      for (int j = 0; j < block.height && same; ++j) {
        for (int i = 0; i < block.width && same; ++i)
          same = pack(image.at(x + i, y + j)) == pack(block.at(i, j));
      }
      if (same) return true;
    }
  }
  return false;
}

// The rows of the printed table: the filter's label after the rank column.
std::vector<std::string> table_order(const std::string& output) {
  std::vector<std::string> labels;
  std::istringstream in(output);
  std::string line;
  bool in_table = false;
  while (std::getline(in, line)) {
    if (line.rfind("rank", 0) == 0) {
      in_table = true;
      continue;
    }
    if (!in_table || line.empty() || !std::isdigit(static_cast<unsigned char>(line[0]))) {
      in_table = false;
      continue;
    }
    std::istringstream fields(line.substr(6));
    std::string label;
    fields >> label;
    labels.push_back(label);
  }
  return labels;
}

TEST_F(ColourBarCli, TextureRanksByTheMeasureNamedAndRefusesAnUnknownOne) {
  const std::string base = "texture --scene " + shipped_scene("texture_checker_horizon.json") +
                           " --filter nearest,trilinear,aniso --supersample 2 --repeat 1 "
                           "--size 96x72 --out " +
                           path("t");
  const Outcome rmse = run_workbench(base);
  ASSERT_EQ(rmse.exit_code, 0) << rmse.output;
  EXPECT_NE(rmse.output.find("ranked by RMSE"), std::string::npos) << rmse.output;
  const std::vector<std::string> order = table_order(rmse.output);
  ASSERT_EQ(order.size(), 3u) << rmse.output;
  EXPECT_EQ(order.back(), "nearest") << "the worst by RMSE";
  EXPECT_NE(order.front(), "nearest");
  for (const char* m : {"psnr", "ssim", "max"}) {
    const Outcome o = run_workbench(base + " --rank-by " + m);
    ASSERT_EQ(o.exit_code, 0) << o.output;
    EXPECT_EQ(table_order(o.output).size(), 3u) << m;
  }
  const Outcome psnr = run_workbench(base + " --rank-by psnr");
  EXPECT_NE(psnr.output.find("ranked by PSNR (dB), higher is better"), std::string::npos);
  EXPECT_EQ(table_order(psnr.output).back(), "nearest");
  const Outcome bad = run_workbench(base + " --rank-by pixels");
  EXPECT_EQ(bad.exit_code, 2);
  EXPECT_NE(bad.output.find("rmse, psnr, ssim or max"), std::string::npos) << bad.output;
  EXPECT_EQ(run_workbench(base + " --threshold 65").exit_code, 2);
}

TEST_F(ColourBarCli, TexturePngsCarryTheirBarsAndTheSheetWrapsWithLevelOfDetailMaps) {
  const Outcome o =
      run_workbench("texture --scene " + shipped_scene("texture_checker_horizon.json") +
                    " --supersample 2 --repeat 1 --size 160x120 --out " + path("t"));
  ASSERT_EQ(o.exit_code, 0) << o.output;
  const TextRenderer text;
  for (const char* kind : {"fetches_", "error_", "lod_"}) {
    const Image8 png = read_png(dir_ / "t" / (std::string(kind) + "trilinear.png"));
    EXPECT_EQ(png.height, 120 + color_bar_height(text)) << kind;
    EXPECT_EQ(png.width, std::max(160, kMinColorBarWidth)) << kind;
  }
  // The error map is signed: both ends of the diverging map's bar are there.
  const Image8 error = read_png(dir_ / "t" / "error_trilinear.png");
  EXPECT_GT(bar_colours_in(error, diverging_color_bar("", 1.0)), 80u);
  const Image8 sheet = read_png(dir_ / "t" / "contact_sheet.png");
  EXPECT_LE(sheet.width, kMaxSheetWidth) << "wrapped into rows, not one strip";
  EXPECT_GT(sheet.height, 2 * 4 * 120) << "two rows or more, of an image and three maps each";
  // Each filter's level-of-detail map is on the sheet.
  const Image8 lod = read_png(dir_ / "t" / "lod_trilinear.png");
  Image8 map(160, 120);
  for (int y = 0; y < 120; ++y) {
    for (int x = 0; x < 160; ++x) map.at(x, y) = lod.at(x, y);
  }
  EXPECT_TRUE(contains(sheet, map));
}

TEST_F(ColourBarCli, CompareAndRenderHeatMapsCarryTheirBars) {
  const TextRenderer text;
  const Outcome c =
      run_workbench("compare --scene " + shipped_scene("default.json") +
                    " --algo zbuffer,painter --repeat 1 --size 160x120 --out " + path("c"));
  ASSERT_EQ(c.exit_code, 0) << c.output;
  const Image8 complexity = read_png(dir_ / "c" / "complexity_zbuffer.png");
  EXPECT_EQ(complexity.height, 120 + color_bar_height(text));
  EXPECT_GT(bar_colours_in(complexity, heat_color_bar("", 4, HeatAxis{})), 80u);
  const Outcome r =
      run_workbench("render --scene " + shipped_scene("default.json") + " --size 160x120 --out " +
                    path("r.png") + " --heat " + path("h.png"));
  ASSERT_EQ(r.exit_code, 0) << r.output;
  EXPECT_EQ(read_png(dir_ / "h.png").height, 120 + color_bar_height(text));
}

TEST_F(ColourBarCli, TheWindowDrawsTheBarUnderAHeatView) {
  const std::string common = "screenshot --scene " + shipped_scene("default.json") +
                             " --panes zbuffer --size 800x700 --out ";
  const Outcome heat = run_workbench(common + path("heat.png") + " --view heat");
  ASSERT_EQ(heat.exit_code, 0) << heat.output;
  const Outcome image = run_workbench(common + path("image.png"));
  ASSERT_EQ(image.exit_code, 0) << image.output;
  // Depth complexity takes a handful of values, so only a drawn bar shows the ramp's colours.
  const ColorBar bar = heat_color_bar("", 4, HeatAxis{});
  EXPECT_GT(bar_colours_in(read_png(dir_ / "heat.png"), bar), 60u);
  EXPECT_LT(bar_colours_in(read_png(dir_ / "image.png"), bar), 20u);
  EXPECT_EQ(run_workbench(common + path("x.png") + " --rank-by bogus").exit_code, 2);
}

}  // namespace
