#include <filesystem>
#include <iostream>

#include "commands/commands.h"
#include "commands/recipe_args.h"
#include "commands/vary.h"
#include "io/image_io.h"
#include "measure/visualize.h"
#include "report/color_bar_image.h"
#include "report/format.h"
#include "report/stats_json.h"
#include "report/summary.h"
#include "shading/flat_color.h"

namespace cgw::cli {
namespace {

constexpr std::size_t kMaxCounterLines = 6;

SheetColumn column_for(const VisibilityResult& r, const VisibilityExperiment& experiment,
                       const Scene& scene, const Image8& reference_image,
                       std::uint32_t max_complexity) {
  SheetColumn c;
  c.title = r.run.label + (r.run.label == experiment.reference_name ? " (reference)" : "");
  c.lines.push_back("time " + format_ms(r.run.time.median_ms) + " ms (median of " +
                    std::to_string(r.run.time.repeat) + ")");
  for (const Counter& k : key_counters(r.run)) {
    if (c.lines.size() > kMaxCounterLines) break;
    c.lines.push_back(short_counter_name(k.name) + " " + format_value(k.value));
  }
  c.lines.push_back("differs from " + experiment.reference_name + ": " +
                    std::to_string(r.error.pixels_differing) + " px");
  c.image = shade_flat(r.run.frame, scene);
  c.depth_complexity =
      heat_map(r.run.frame.depth_complexity, r.run.frame.width, r.run.frame.height, max_complexity);
  c.depth_complexity_bar =
      heat_color_bar("depth complexity", max_complexity, HeatAxis{"polygons per pixel"});
  c.difference = difference_image(reference_image, r.error.mask);
  c.difference_caption = "vs " + experiment.reference_name + " (magenta: differs)";
  return c;
}

int run_compare(const Args& args) {
  if (asks_for_frames(args)) return run_vary(args, true);
  const Scene scene = load_cli_scene(args);
  const std::filesystem::path dir = args.require("out");
  const auto algorithms = parse_visibility_choices(args.get("algo").value_or("all"));
  const int repeat = args.get_int("repeat", kDefaultRepeat, 1, kMaxRepeat);
  const ScreenScene screen = build_screen_scene(scene);
  const VisibilityExperiment experiment =
      run_visibility_experiment(screen, algorithms, args.algorithm_options(), repeat);

  std::filesystem::create_directories(dir);
  const Image8 reference_image = shade_flat(experiment.reference, scene);
  std::uint32_t max_complexity = 1;  // one scale for all heat maps, so they can be compared
  for (const VisibilityResult& r : experiment.results) {
    for (std::uint32_t v : r.run.frame.depth_complexity)
      max_complexity = std::max(max_complexity, v);
  }
  std::vector<SheetColumn> columns;
  for (const VisibilityResult& r : experiment.results) {
    columns.push_back(column_for(r, experiment, scene, reference_image, max_complexity));
    const SheetColumn& c = columns.back();
    const std::string stem = label_to_file_stem(r.run.label);
    write_png(dir / (stem + ".png"), c.image);
    write_png(dir / ("complexity_" + stem + ".png"),
              with_color_bar(c.depth_complexity, *c.depth_complexity_bar));
    write_png(dir / ("diff_" + stem + ".png"), c.difference);
  }
  const std::string heading = scene.source + "  " + std::to_string(screen.width()) + "x" +
                              std::to_string(screen.height()) + ", " +
                              std::to_string(scene.polygons.size()) + " polygons";
  write_png(dir / "contact_sheet.png", make_contact_sheet(heading, columns));
  write_json_file(dir / "stats.json", stats_json(scene, screen, experiment));
  print_table(std::cout, experiment);
  std::cout << "wrote " << (dir / "contact_sheet.png").string() << ", "
            << (dir / "stats.json").string()
            << " and one PNG per algorithm (image, complexity_*, diff_*)\n";
  return kExitOk;
}

}  // namespace

Command compare_command() {
  Command c{
      {"compare",
       "The main job: run visibility algorithms side by side on a scene and write one PNG per "
       "algorithm, a contact sheet, difference images against the reference and stats.json.",
       "--scene F --out DIR [--algo all|A,B] [--repeat N] [--size WxH]",
       {scene_flag(),
        max_texels_flag(),
        {"out", "DIR", "output folder (created if missing; our files in it are overwritten)"},
        {"algo", "LIST",
         "'all' (default) or a comma-separated list of NAME or NAME:OPTION=VALUE variants, "
         "e.g. zbuffer,zbuffer:depth-format=fixed16"},
        repeat_flag(kDefaultRepeat),
        size_flag(),
        vary_flag(),
        profile_row_flag()},
       true},
      run_compare};
  const std::vector<FlagSpec> stages = stage_flags(true);
  c.spec.flags.insert(c.spec.flags.end(), stages.begin(), stages.end());
  return c;
}

}  // namespace cgw::cli
