// workbench colour (alias: color): the end of chapter 8, colour (颜色模型), as pictures.
//   1. the monochrome model (单色模型): n + 1 grey levels after Weber's law, Y_i = Y0^((n-i)/n),
//      drawn as bars above the same number of levels spaced linearly (weber_ramp.png), and their
//      values printed as a table;
//   2. the colour models (RGB, CMY, YIQ, HSV, HSL): a hue sweep decomposed into each model's
//      three channels, each shown as a grey image (models.png).
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <iostream>

#include "color/weber_ramp.h"
#include "commands/commands.h"
#include "io/image_io.h"
#include "report/colour_report.h"
#include "report/text_renderer.h"

namespace cgw::cli {
namespace {

constexpr int kMaxLevels = 128;
constexpr double kMinDarkest = 0.0001;
constexpr double kMaxDarkest = 0.9999;

void print_levels(std::ostream& out, int n, double y0) {
  const std::vector<double> weber = weber_levels(n, y0), linear = linear_levels(n, y0);
  char line[128];
  std::snprintf(
      line, sizeof line,
      "Weber ramp: n = %d, Y0 = %g: Y_i = Y0^((n-i)/n), each level %.4f times the one before\n", n,
      y0, std::pow(y0, -1.0 / n));
  out << line;
  out << "   i    Weber Y_i  sRGB code    linear Y_i  sRGB code\n";
  for (int i = 0; i <= n; ++i) {
    const double w = weber[std::size_t(i)], l = linear[std::size_t(i)];
    std::snprintf(line, sizeof line, "%4d  %11.6f  %9d  %12.6f  %9d\n", i, w,
                  int(linear_to_srgb8(static_cast<float>(w))), l,
                  int(linear_to_srgb8(static_cast<float>(l))));
    out << line;
  }
}

int run_colour(const Args& args) {
  const std::filesystem::path dir = args.require("out");
  const int levels = args.get_int("levels", kDefaultWeberLevels, 1, kMaxLevels);
  const double y0 = args.has("y0") ? number_option("workbench colour", {{"y0", *args.get("y0")}},
                                                   "y0", kMinDarkest, kMaxDarkest)
                                   : kDefaultDarkestIntensity;
  std::filesystem::create_directories(dir);
  const TextRenderer text;
  write_png(dir / "weber_ramp.png", weber_ramp_image(levels, y0, text));
  write_png(dir / "models.png", color_models_image(text));
  print_levels(std::cout, levels, y0);
  std::cout << "wrote " << (dir / "weber_ramp.png").string() << ", "
            << (dir / "models.png").string() << "\n";
  return kExitOk;
}

CommandSpec colour_spec(const std::string& name) {
  return {name,
          "The colour models of chapter 8: a Weber-law grey ramp against a linear one "
          "(weber_ramp.png, levels printed) and a hue sweep split into the channels of RGB, CMY, "
          "YIQ, HSV and HSL (models.png).",
          "--out DIR [--levels N] [--y0 Y]",
          {{"out", "DIR", "output folder (created if missing; our files in it are overwritten)"},
           {"levels", "N",
            "n: the ramps have n + 1 levels, i = 0..n, 1 to " + std::to_string(kMaxLevels) +
                " (default " + std::to_string(kDefaultWeberLevels) + ")"},
           {"y0", "Y", "the darkest displayable intensity Y0, 0.0001 to 0.9999 (default 0.02)"}}};
}

}  // namespace

Command colour_command() { return {colour_spec("colour"), run_colour}; }
Command color_command() { return {colour_spec("color"), run_colour}; }

}  // namespace cgw::cli
