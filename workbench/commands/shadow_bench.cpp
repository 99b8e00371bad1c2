// workbench bench --family shadow: speed against error of the shadow family. On each scene
// (the Cornell box, a thin wall, a pole), the shadow z-buffer at a sweep of map resolutions and
// biases, with and without percentage-closer filtering, beside shadow-polygons and the
// reference, shadow-rays: each timed (the stage's preparation plus the shading that asks it,
// medians) and measured against shadow-rays at every pixel (the fraction of covered pixels
// whose shadow is wrong: acne, aliasing or a leak). JSON, CSV and an SVG with the Pareto front.
#include <filesystem>
#include <iomanip>
#include <iostream>

#include "commands/commands.h"
#include "frame/render_frame.h"
#include "report/bench_report.h"
#include "report/format.h"
#include "scene/scene_loader.h"

namespace cgw::cli {
namespace {

std::vector<std::string> sweep(bool quick) {
  std::vector<std::string> out;
  const std::vector<int> resolutions =
      quick ? std::vector<int>{128, 512} : std::vector<int>{128, 256, 512, 1024, 2048};
  for (int r : resolutions) {
    const std::string res = "shadow-zbuffer:resolution=" + std::to_string(r);
    out.push_back(res);                    // no bias: acne
    out.push_back(res + ":slope-bias=1");  // slope-scaled: the cure
    out.push_back(res + ":bias=0.1");      // constant: cures acne here, leaks
    if (!quick) out.push_back(res + ":slope-bias=2:pcf=3");
  }
  out.push_back("shadow-polygons");
  out.push_back("shadow-rays");
  return out;
}

std::string stem_of(const std::string& file) { return std::filesystem::path(file).stem().string(); }

}  // namespace

int run_shadow_bench(const Args& args) {
  const std::filesystem::path dir = args.require("out");
  const bool quick = args.has("quick");
  const int repeat = args.get_int("repeat", quick ? 1 : kDefaultRepeat, 1, kMaxRepeat);
  const std::string files = args.get("scenes").value_or(
      "scenes/shadow_cornell_box_30.json,scenes/shadow_thin_wall.json,scenes/shadow_pole.json");
  const std::vector<std::string> choices = args.has("algo") ? args.get_list("algo") : sweep(quick);
  const std::string shading = "phong";

  std::vector<BenchRow> rows;
  for (const std::string& file : split_list(files)) {
    const Scene scene = load_cli_scene_file(args, file);
    const ScreenScene screen = build_screen_scene(scene);
    Recipe recipe;
    recipe.set(Stage::shading, shading);
    const Frame reference = render_frame(scene, screen, reference_recipe(recipe, Stage::shadow));
    for (const std::string& choice : choices) {
      recipe.set(Stage::shadow, choice);
      std::vector<double> ms;
      std::optional<Frame> f;
      for (int r = 0; r < repeat; ++r) {
        f = render_frame(scene, screen, recipe);
        ms.push_back(f->counters.get("shadow/build_ms") + f->shading_time.median_ms);
      }
      const FrameComparison c = compare_frames(*f, reference);
      const ShadowComparison& s = c.shadow.value();
      const double covered = f->counters.get("visibility/pixels_covered");
      BenchRow row;
      row.scene = stem_of(file);
      row.series = stem_of(file);
      row.triangles = scene.polygons.size();
      row.width = screen.width(), row.height = screen.height();
      row.label = recipe.shadow.label;
      row.ran = true;
      row.time = summarize_times(ms);
      row.counters = f->counters;
      row.counters.set("shadow/acne_pixels", double(s.acne_pixels));
      row.counters.set("shadow/aliasing_pixels", double(s.aliasing_pixels));
      row.counters.set("shadow/leak_pixels", double(s.leak_pixels));
      row.counters.set("shading/rmse", c.error.rmse);
      row.reference = "shadow-rays (" + reference.recipe.label() + ")";
      std::uint64_t wrong = 0;
      for (std::uint8_t k : s.kind) wrong += k ? 1 : 0;
      row.pixels_differing = wrong;
      row.fraction = covered > 0 ? double(wrong) / covered : 0.0;
      rows.push_back(row);
    }
  }
  std::cout << std::left << std::setw(24) << "scene" << std::setw(48) << "shadow" << std::setw(11)
            << "ms" << std::setw(8) << "acne" << std::setw(10) << "aliasing" << std::setw(8)
            << "leaks"
            << "wrong %\n";
  for (const BenchRow& r : rows) {
    std::cout << std::setw(24) << r.scene << std::setw(48) << r.label << std::setw(11)
              << format_ms(r.time.median_ms) << std::setw(8) << r.counters.get("shadow/acne_pixels")
              << std::setw(10) << r.counters.get("shadow/aliasing_pixels") << std::setw(8)
              << r.counters.get("shadow/leak_pixels") << format_value(100.0 * r.fraction) << "\n";
  }
  std::filesystem::create_directories(dir);
  write_json_file(dir / "bench.json", bench_json(rows));
  write_bench_csv(dir / "bench.csv", rows);
  write_bench_svg(dir / "bench.svg", rows,
                  "x = shadow preparation + shading, y = fraction of covered pixels whose shadow "
                  "differs from shadow-rays'");
  std::cout << "wrote " << (dir / "bench.json").string() << ", bench.csv, bench.svg\n";
  return kExitOk;
}

}  // namespace cgw::cli
