// workbench bench --family shading: the teaching plot of chapter 9. Flat, Gouraud and Phong
// shading of a sphere and a torus at tessellation levels from coarse to fine, each timed (the
// surface buffer and the shading step) and measured against the exact surface (RMSE, display
// terms), written as the bench's JSON, CSV and SVG (time against RMSE, Pareto front). The table
// after it answers the course's question: how fine must Gouraud's tessellation be to match Phong's?
#include <algorithm>
#include <filesystem>
#include <iomanip>
#include <iostream>
#include <optional>

#include "commands/commands.h"
#include "frame/render_frame.h"
#include "report/bench_report.h"
#include "report/format.h"
#include "scene/scene_loader.h"

namespace cgw::cli {
namespace {

std::string surface_scene_text(const std::string& kind, int slices, int width, int height) {
  const std::string shape = kind == "torus"
                                ? R"("type": "torus", "radius": 0.45, "major_radius": 1.1)"
                                : R"("type": "sphere", "radius": 1.3)";
  return R"({"image": {"width": )" + std::to_string(width) + R"(, "height": )" +
         std::to_string(height) +
         R"(}, "camera": {"eye": [0, 1.6, 4.2], "fovy": 45}, "ambient": [0.1, 0.1, 0.1],
    "materials": [{"name": "m", "ambient": [0.6, 0.3, 0.2], "diffuse": [0.7, 0.35, 0.25], "specular": [0.6, 0.6, 0.6], "exponent": 40}],
    "lights": [{"type": "point", "position": [3, 4, 4], "intensity": [0.9, 0.9, 0.85]},
               {"type": "point", "position": [-4, 1, 2], "intensity": [0.25, 0.3, 0.45]}],
    "surfaces": [{)" +
         shape + R"(, "slices": )" + std::to_string(slices) + R"(, "stacks": )" +
         std::to_string(std::max(kind == "torus" ? 3 : 2, slices / 2)) + R"(, "material": "m"}]})";
}

std::vector<int> parse_levels(const std::string& text) {
  std::vector<int> out;
  for (const std::string& item : split_list(text)) {
    out.push_back(static_cast<int>(parse_whole_number(item, "--levels item (slices)", 3, 1024)));
  }
  if (out.empty()) throw UsageError("--levels " + text + ": slices in [3, 1024], e.g. 8,16,32");
  return out;
}

}  // namespace

// --scale: the speed target. Per-pixel Blinn under 8 coloured point lights at 1024x768
// (scenes/bench/shading_8_lights.json): our fast path (phong:precision=float) on N threads
// against llvmpipe's GLSL per-pixel shader (gl-blinn-glsl), in alternating rounds so that a slow
// spell of a shared machine falls on both; and the fast path's error against the readable
// double-precision path and against the exact surface.
int run_shading_scale_bench(const Args& args) {
  const std::filesystem::path dir = args.require("out");
  const int threads = args.get_int("threads", 2, 1, 64);
  const int rounds = args.get_int("repeat", args.has("quick") ? 2 : 7, 1, kMaxRepeat);
  const std::string file = args.get("scenes").value_or("scenes/bench/shading_8_lights.json");
  Scene scene = load_cli_scene_file(args, file);
  if (auto size = args.get("size")) {
    const auto [w, h] = parse_size(*size);
    scene.image.width = w, scene.image.height = h;
  } else if (args.has("quick")) {
    scene.image.width /= 4, scene.image.height /= 4;
  }
  const ScreenScene screen = build_screen_scene(scene);
  const std::string ours = "phong:precision=float:threads=" + std::to_string(threads);
  const auto recipe_for = [](const std::string& shading) {
    Recipe r;
    r.set(Stage::shading, shading);
    r.set(Stage::illumination, "blinn");
    return r;
  };
  const bool have_gl = ShadingRegistry::instance().find("gl-blinn-glsl") != nullptr;
  std::vector<double> ours_ms, gl_ms, ratio;
  std::optional<Frame> ours_frame, gl_frame;
  FrameOptions warm;
  for (int round = 0; round < rounds + 1; ++round) {  // round 0 warms up (GL compiles its shaders)
    Frame f = render_frame(scene, screen, recipe_for(ours), warm);
    const double t = f.surface_time.median_ms + f.shading_time.median_ms;
    double g = 0.0;
    if (have_gl) {
      Frame gf = render_frame(scene, screen, recipe_for("gl-blinn-glsl"), warm);
      g = gf.shading_time.median_ms;
      gl_frame = std::move(gf);
    }
    ours_frame = std::move(f);
    if (round == 0) continue;
    ours_ms.push_back(t);
    if (have_gl) {
      gl_ms.push_back(g);
      ratio.push_back(g / t);
    }
  }
  const Frame readable = render_frame(scene, screen, recipe_for("phong"));
  const Frame exact = render_frame(scene, screen, recipe_for("exact"));
  const FrameComparison vs_double = compare_frames(*ours_frame, readable);
  const FrameComparison vs_exact = compare_frames(*ours_frame, exact);
  const double pixels = ours_frame->counters.get("visibility/pixels_covered");
  const TimingStats o = summarize_times(ours_ms), g = summarize_times(gl_ms),
                    r = summarize_times(ratio);
  std::cout << file << " " << screen.width() << "x" << screen.height() << ", "
            << scene.lights.size() << " lights, " << format_value(pixels) << " pixels covered, "
            << rounds << " rounds\n";
  std::cout << "  ours (" << ours << ", surface buffer + shading): " << format_ms(o.median_ms)
            << " ms median, " << format_value(pixels / o.median_ms / 1e3) << " Mpixels/s\n";
  if (have_gl) {
    std::cout << "  llvmpipe gl-blinn-glsl (the whole draw and read-back): "
              << format_ms(g.median_ms) << " ms median, "
              << format_value(pixels / g.median_ms / 1e3) << " Mpixels/s\n";
    std::cout << "  ours / llvmpipe rate: median " << format_value(r.median_ms) << " (rounds "
              << format_value(r.min_ms) << " .. " << format_value(r.max_ms) << "); target >= 1: "
              << (r.min_ms >= 1.0      ? "met in every round"
                  : r.median_ms >= 1.0 ? "met in the median"
                                       : "NOT met")
              << "\n";
  } else {
    std::cout << "  llvmpipe: gl-blinn-glsl is not registered here\n";
  }
  std::cout << "  against the double-precision path: max "
            << format_value(vs_double.error.max_error * 255.0) << " steps, within one step "
            << format_value(100.0 * vs_double.error.within_one_step) << " %; target within 1/255: "
            << (vs_double.error.max_error <= 1.0 / 255 + 1e-9 ? "met" : "NOT met") << "\n";
  std::cout << "  against the exact surface: RMSE " << format_value(vs_exact.error.rmse) << "\n";
  nlohmann::ordered_json doc = {
      {"scene", file},
      {"width", screen.width()},
      {"height", screen.height()},
      {"lights", scene.lights.size()},
      {"pixels_covered", pixels},
      {"rounds", rounds},
      {"ours",
       {{"shading", ours}, {"median_ms", o.median_ms}, {"min_ms", o.min_ms}, {"max_ms", o.max_ms}}},
      {"max_error_vs_double", vs_double.error.max_error},
      {"within_one_step_vs_double", vs_double.error.within_one_step},
      {"rmse_vs_exact", vs_exact.error.rmse}};
  if (have_gl) {
    doc["llvmpipe"] = {{"shading", "gl-blinn-glsl"},
                       {"median_ms", g.median_ms},
                       {"min_ms", g.min_ms},
                       {"max_ms", g.max_ms}};
    doc["rate_ratio"] = {{"median", r.median_ms}, {"min", r.min_ms}, {"max", r.max_ms}};
  }
  std::filesystem::create_directories(dir);
  write_json_file(dir / "shading_scale.json", doc);
  std::cout << "wrote " << (dir / "shading_scale.json").string() << "\n";
  return kExitOk;
}

int run_shading_bench(const Args& args) {
  if (args.has("scale")) return run_shading_scale_bench(args);
  const std::filesystem::path dir = args.require("out");
  const bool quick = args.has("quick");
  const int repeat = args.get_int("repeat", quick ? 1 : kDefaultRepeat, 1, kMaxRepeat);
  const auto [width, height] = parse_size(args.get("size").value_or(quick ? "160x120" : "640x480"));
  const std::vector<int> levels =
      parse_levels(args.get("levels").value_or(quick ? "6,12,24" : "6,8,12,16,24,32,48,64,96"));
  const std::vector<Choice> methods =
      parse_choices(ShadingRegistry::instance(), args.get("algo").value_or("flat,gouraud,phong"));
  const std::string illumination = args.get("illumination").value_or("blinn");

  std::vector<BenchRow> rows;
  for (const std::string kind : {"sphere", "torus"}) {
    for (int slices : levels) {
      const std::string name = kind + " slices=" + std::to_string(slices);
      const Scene scene = parse_scene(surface_scene_text(kind, slices, width, height), name, ".");
      const ScreenScene screen = build_screen_scene(scene);
      Recipe recipe;
      recipe.set(Stage::illumination, illumination);
      const Frame reference = render_frame(scene, screen, reference_recipe(recipe));
      for (const Choice& method : methods) {
        recipe.shading = method;
        FrameOptions options;
        options.repeat = repeat;
        const Frame f = render_frame(scene, screen, recipe, options);
        const FrameComparison c = compare_frames(f, reference);
        BenchRow row;
        row.scene = name;
        row.series = kind;
        row.triangles = scene.polygons.size();
        row.width = width, row.height = height;
        row.label = method.label;
        row.ran = true;
        row.time = f.shading_time;
        row.time.median_ms += f.surface_time.median_ms;
        row.time.min_ms += f.surface_time.min_ms;
        row.time.max_ms += f.surface_time.max_ms;
        row.counters = f.counters;
        row.counters.set("shading/rmse", c.error.rmse);
        row.counters.set("shading/max_error", c.error.max_error);
        row.reference = "exact surface (" + reference.recipe.label() + ")";
        row.fraction = c.error.rmse;
        row.pixels_differing = c.pixels_beyond_one_step;
        rows.push_back(row);
      }
    }
  }
  std::cout << std::left << std::setw(22) << "scene" << std::setw(11) << "triangles"
            << std::setw(10) << "method" << std::setw(12) << "ms" << std::setw(11) << "RMSE"
            << "beyond 1 step\n";
  for (const BenchRow& r : rows) {
    std::cout << std::setw(22) << r.scene << std::setw(11) << r.triangles << std::setw(10)
              << r.label << std::setw(12) << format_ms(r.time.median_ms) << std::setw(11)
              << format_value(r.fraction) << r.pixels_differing << "\n";
  }
  // For each Phong level: the coarsest Gouraud level at least as close to the exact surface.
  std::cout << "\nGouraud needed to match Phong (RMSE against the exact surface):\n";
  for (const BenchRow& p : rows) {
    if (p.label != "phong") continue;
    const BenchRow* match = nullptr;
    for (const BenchRow& g : rows) {
      if (g.label == "gouraud" && g.series == p.series && g.fraction <= p.fraction &&
          (!match || g.triangles < match->triangles))
        match = &g;
    }
    std::cout << "  " << std::setw(20) << p.scene << " phong RMSE " << std::setw(10)
              << format_value(p.fraction) << " " << format_ms(p.time.median_ms) << " ms: "
              << (match ? "gouraud at " + std::to_string(match->triangles) + " triangles (" +
                              match->scene + "), " + format_ms(match->time.median_ms) + " ms"
                        : std::string("no gouraud level measured is as close"))
              << "\n";
  }
  std::filesystem::create_directories(dir);
  write_json_file(dir / "bench.json", bench_json(rows));
  write_bench_csv(dir / "bench.csv", rows);
  write_bench_svg(dir / "bench.svg", rows,
                  "x = surface buffer + shading, y = RMSE against the exact surface, sRGB 0..1");
  std::cout << "wrote " << (dir / "bench.json").string() << ", bench.csv, bench.svg\n";
  return kExitOk;
}

}  // namespace cgw::cli
