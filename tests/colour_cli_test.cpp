// `workbench colour` as a user runs it: both pictures at their sizes, the Weber ramp's bars at
// the values of the course's formula (read back from the PNG), the table, and bad input.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <string>

#include "io/image_io.h"
#include "report/colour_report.h"
#include "workbench_runner.h"

namespace {

using cgw::test::Outcome;
Outcome run(const std::string& arguments) { return cgw::test::run_workbench(arguments); }

class ColourCli : public cgw::test::WorkbenchTest {};

// IEC 61966-2-1's encoding, written out here in double: what code a luminance should get.
int expected_code(double linear) {
  const double e =
      linear <= 0.0031308 ? 12.92 * linear : 1.055 * std::pow(linear, 1.0 / 2.4) - 0.055;
  return static_cast<int>(std::lround(255.0 * e));
}

// The bar's colour at its centre, after checking that the whole bar is that one grey.
int bar_code(const cgw::Image8& image, int left, int top) {
  using L = cgw::WeberRampLayout;
  const cgw::Rgb8 c = image.at(left + L::kBarWidth / 2, top + L::kBarHeight / 2);
  EXPECT_TRUE(c.r == c.g && c.g == c.b) << "a grey";
  for (int j = top; j < top + L::kBarHeight; ++j) {
    for (int i = left; i < left + L::kBarWidth; ++i) {
      if (!(image.at(i, j) == c)) {
        ADD_FAILURE() << "bar at x " << left << " is not uniform at (" << i << ", " << j << ")";
        return c.r;
      }
    }
  }
  return c.r;
}

TEST_F(ColourCli, WritesTheWeberRampAndTheModelsStripAtTheirSizes) {
  const Outcome o = run("colour --out " + path("out"));
  ASSERT_EQ(o.exit_code, 0) << o.output;
  const cgw::Image8 ramp = cgw::read_png(dir_ / "out" / "weber_ramp.png");
  EXPECT_EQ(ramp.width, 2 * 8 + 17 * 32) << "16 levels: 17 bars of 32 px and two margins of 8";
  EXPECT_EQ(ramp.height, 2 * 8 + 2 * (20 + 96)) << "two ramps, each under a caption";
  const cgw::Image8 models = cgw::read_png(dir_ / "out" / "models.png");
  EXPECT_EQ(models.width, 2 * 8 + 48 + 3 * 240 + 2 * 8);
  EXPECT_EQ(models.height, 2 * 8 + 6 * (20 + 120) + 5 * 8) << "the sweep and five models";
  EXPECT_NE(o.output.find("Weber ramp: n = 16, Y0 = 0.02"), std::string::npos) << o.output;
}

TEST_F(ColourCli, RampBarsFollowTheFormulaWhenReadBack) {
  const int n = 8;
  const double y0 = 0.05;
  const Outcome o = run("colour --levels 8 --y0 0.05 --out " + path("out"));
  ASSERT_EQ(o.exit_code, 0) << o.output;
  const cgw::Image8 ramp = cgw::read_png(dir_ / "out" / "weber_ramp.png");
  const cgw::WeberRampLayout layout{.levels = n};
  ASSERT_EQ(ramp.width, layout.width());
  ASSERT_EQ(ramp.height, layout.height());
  int previous = -1;
  for (int i = 0; i <= n; ++i) {
    const double weber = std::pow(y0, static_cast<double>(n - i) / n);  // Y_i = Y0^((n-i)/n)
    const double linear = y0 + (1.0 - y0) * i / n;
    const int w = bar_code(ramp, layout.bar_left(i), layout.weber_top());
    const int l = bar_code(ramp, layout.bar_left(i), layout.linear_top());
    // Float against double arithmetic may round a code the other way, never by more.
    EXPECT_LE(std::abs(w - expected_code(weber)), 1) << "Weber bar " << i << ", Y " << weber;
    EXPECT_LE(std::abs(l - expected_code(linear)), 1) << "linear bar " << i << ", Y " << linear;
    EXPECT_GT(w, previous) << "brighter left to right";
    previous = w;
    // The printed table has this row: index, Y_i to six decimals.
    char row[64];
    std::snprintf(row, sizeof row, "%4d  %11.6f", i, weber);
    EXPECT_NE(o.output.find(row), std::string::npos) << row << " in\n" << o.output;
  }
  EXPECT_EQ(bar_code(ramp, layout.bar_left(n), layout.weber_top()), 255) << "Y_n = 1";
  EXPECT_EQ(bar_code(ramp, layout.bar_left(0), layout.weber_top()),
            bar_code(ramp, layout.bar_left(0), layout.linear_top()))
      << "both ramps start at Y0";
}

TEST_F(ColourCli, ModelsStripShowsEachChannelAsAGreyImage) {
  const Outcome o = run("color --out " + path("out"));  // the other spelling
  ASSERT_EQ(o.exit_code, 0) << o.output;
  using L = cgw::ColorModelsLayout;
  const cgw::Image8 models = cgw::read_png(dir_ / "out" / "models.png");
  ASSERT_EQ(models.width, L::width());
  for (int row = 1; row < L::kRows; ++row) {
    for (int column = 0; column < 3; ++column) {
      for (int j = 0; j < L::kTileHeight; j += 7) {
        for (int i = 0; i < L::kTileWidth; i += 7) {
          const cgw::Rgb8 c = models.at(L::tile_left(column) + i, L::tile_top(row) + j);
          ASSERT_TRUE(c.r == c.g && c.g == c.b) << "row " << row << " column " << column;
        }
      }
    }
  }
  // The sweep's middle row holds the pure hues, column 0 pure red: white in the rgb row's R tile,
  // black in its G tile.
  const cgw::Rgb8 red = models.at(L::tile_left(0), L::tile_top(0) + L::kTileHeight / 2);
  EXPECT_EQ(red, (cgw::Rgb8{255, 0, 0}));
  EXPECT_EQ(models.at(L::tile_left(0), L::tile_top(1) + L::kTileHeight / 2).r, 255);
  EXPECT_EQ(models.at(L::tile_left(1), L::tile_top(1) + L::kTileHeight / 2).r, 0);
}

TEST_F(ColourCli, MissingOutOrBadLevelsAreUsageErrors) {
  const Outcome none = run("colour");
  EXPECT_EQ(none.exit_code, 2) << none.output;
  EXPECT_NE(none.output.find("needs --out"), std::string::npos) << none.output;
  EXPECT_FALSE(std::filesystem::exists(dir_ / "weber_ramp.png"));
  for (const char* bad :
       {"--levels 0", "--levels 129", "--levels x", "--y0 0", "--y0 1.5", "--y0 dark"}) {
    const Outcome o = run(std::string("colour ") + bad + " --out " + path("out"));
    EXPECT_EQ(o.exit_code, 2) << bad << ": " << o.output;
  }
}

TEST_F(ColourCli, BothSpellingsHaveHelpAndAnUnwritableFolderIsAFailure) {
  for (const std::string name : {"colour", "color"}) {
    const Outcome o = run(name + " --help");
    EXPECT_EQ(o.exit_code, 0) << name;
    EXPECT_NE(o.output.find("usage: workbench " + name + " --out DIR"), std::string::npos)
        << o.output;
  }
  const Outcome o = run("colour --out /proc/cgw-colour-out");
  EXPECT_EQ(o.exit_code, 1) << o.output;
}

}  // namespace
