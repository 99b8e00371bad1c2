// workbench bench --family raytrace: speed against error of Whitted's limits. On each ray-tracing
// scene, whitted at a sweep of max-depth x min-weight, each timed (the rays of the frame,
// medians) and measured against the same tracer run deep (max-depth 32, min-weight 1e-6): the
// RMSE of the colours (sRGB-encoded), the rays it cast and how many of them each limit stopped.
// JSON, CSV and an SVG with the Pareto front.
#include <filesystem>
#include <iomanip>
#include <iostream>

#include "commands/commands.h"
#include "frame/render_frame.h"
#include "report/bench_report.h"
#include "report/format.h"

namespace cgw::cli {
namespace {

std::vector<std::string> sweep(bool quick, const std::string& extra) {
  const std::vector<int> depths =
      quick ? std::vector<int>{1, 3, 5} : std::vector<int>{0, 1, 2, 3, 5, 8, 12};
  const std::vector<std::string> weights =
      quick ? std::vector<std::string>{"0.02", "0.004"}
            : std::vector<std::string>{"0.1", "0.02", "0.004", "0.0001"};
  std::vector<std::string> out;
  for (int d : depths) {
    for (const std::string& w : weights)
      out.push_back("whitted:max-depth=" + std::to_string(d) + ":min-weight=" + w + extra);
  }
  return out;
}

std::string stem_of(const std::string& file) { return std::filesystem::path(file).stem().string(); }

}  // namespace

int run_raytrace_bench(const Args& args) {
  const std::filesystem::path dir = args.require("out");
  const bool quick = args.has("quick");
  const int repeat = args.get_int("repeat", quick ? 1 : kDefaultRepeat, 1, kMaxRepeat);
  const std::string files = args.get("scenes").value_or(
      "scenes/raytrace_glass_sphere.json,scenes/raytrace_cornell_box.json,"
      "scenes/raytrace_facing_mirrors.json,scenes/raytrace_air_bubble.json");
  const std::string threads = std::to_string(args.get_int("threads", 1, 1, 64));
  const std::string extra = ":shadows=filtered:threads=" + threads;
  const std::vector<std::string> choices =
      args.has("algo") ? args.get_list("algo") : sweep(quick, extra);

  std::vector<BenchRow> rows;
  for (const std::string& file : split_list(files)) {
    const Scene scene = load_cli_scene_file(args, file);
    const ScreenScene screen = build_screen_scene(scene);
    Recipe recipe;
    recipe.set(Stage::raytrace, choices.front());
    const Frame reference = render_frame(scene, screen, reference_recipe(recipe, Stage::raytrace));
    for (const std::string& choice : choices) {
      recipe.set(Stage::raytrace, choice);
      FrameOptions options;
      options.repeat = repeat;
      const Frame f = render_frame(scene, screen, recipe, options);
      const FrameComparison c = compare_frames(f, reference);
      BenchRow row;
      row.scene = stem_of(file);
      row.series = stem_of(file);
      row.triangles = f.raytraced->triangles;
      row.width = screen.width(), row.height = screen.height();
      row.label = recipe.raytrace.label;
      row.ran = true;
      row.time = summarize_times({f.raytraced->trace_ms});
      row.counters = f.counters;
      row.counters.set("shading/rmse", c.error.rmse);
      row.counters.set("shading/max_error", c.error.max_error);
      row.reference = reference.recipe.raytrace.label;
      row.pixels_differing = c.pixels_beyond_one_step;
      row.fraction = c.error.rmse;
      rows.push_back(row);
    }
  }
  std::cout << std::left << std::setw(24) << "scene" << std::setw(72) << "raytrace" << std::setw(11)
            << "ms" << std::setw(10) << "rays" << std::setw(10) << "by depth" << std::setw(11)
            << "by weight"
            << "RMSE\n";
  for (const BenchRow& r : rows) {
    const double rays =
        r.counters.get("raytrace/primary_rays") + r.counters.get("raytrace/reflected_rays") +
        r.counters.get("raytrace/refracted_rays") + r.counters.get("raytrace/shadow_rays");
    std::cout << std::setw(24) << r.scene << std::setw(72) << r.label << std::setw(11)
              << format_ms(r.time.median_ms) << std::setw(10) << rays << std::setw(10)
              << r.counters.get("raytrace/stopped_by_depth") << std::setw(11)
              << r.counters.get("raytrace/stopped_by_weight") << format_value(r.fraction) << "\n";
  }
  std::filesystem::create_directories(dir);
  write_json_file(dir / "bench.json", bench_json(rows));
  write_bench_csv(dir / "bench.csv", rows);
  write_bench_svg(dir / "bench.svg", rows,
                  "x = tracing time (median), y = RMSE (sRGB-encoded) against whitted traced "
                  "deep (max-depth 32, min-weight 1e-6)");
  std::cout << "wrote " << (dir / "bench.json").string() << ", bench.csv, bench.svg\n";
  return kExitOk;
}

}  // namespace cgw::cli
