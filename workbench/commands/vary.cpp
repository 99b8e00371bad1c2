#include "commands/vary.h"

#include <algorithm>
#include <filesystem>
#include <iomanip>
#include <iostream>

#include "commands/commands.h"
#include "commands/recipe_args.h"
#include "frame/render_frame.h"
#include "io/image_io.h"
#include "measure/visibility_experiment.h"
#include "measure/visualize.h"
#include "report/color_bar_image.h"
#include "report/format.h"
#include "report/frame_json.h"
#include "report/profile_plot.h"
#include "report/summary.h"
#include "shadow/shadow_images.h"

namespace cgw::cli {
namespace {

constexpr double kErrorHeatFullScale = 16.0 / 255.0;  // 16 8-bit steps: red

SheetColumn column_for(const FrameResult& r, const Frame& reference, std::uint32_t max_lights) {
  SheetColumn c;
  const Frame& f = r.frame;
  c.title = f.recipe.label();
  c.lines.push_back(
      "visibility " + format_ms(f.visibility.time.median_ms) + " ms, shading " +
      format_ms(f.surface_time.median_ms + f.shading_time.median_ms + f.transparency_ms) + " ms");
  c.lines.push_back("evaluations " + format_value(f.counters.get("shading/lighting_evaluations")) +
                    ", pow " + format_value(f.counters.get("shading/pow_calls")));
  c.lines.push_back("RMSE " + format_value(r.against_reference.error.rmse) + ", max " +
                    format_value(r.against_reference.error.max_error * 255.0) + " steps");
  c.lines.push_back(
      "within 1 step: " + format_value(100.0 * r.against_reference.error.within_one_step) + " %");
  c.image = f.image();
  if (const auto& shadow = r.against_reference.shadow) {
    // A frame with shadows: where they part from the reference's, in place of lights per pixel.
    c.lines.push_back("shadow " + format_ms(f.counters.get("shadow/build_ms")) +
                      " ms build; px: acne " + format_value(double(shadow->acne_pixels)) +
                      ", aliasing " + format_value(double(shadow->aliasing_pixels)) + ", leaks " +
                      format_value(double(shadow->leak_pixels)));
    c.depth_complexity = shadow_error_image(c.image, shadow->kind);
    c.depth_complexity_caption = "acne red, leaks blue, aliasing yellow";
  } else if (!f.layers_per_pixel.empty()) {
    // Transparency: how many layers each pixel composited, in place of lights per pixel.
    c.lines.push_back("layers: mean " +
                      format_value(f.counters.get("transparency/layers_per_pixel")) + ", max " +
                      format_value(f.counters.get("transparency/max_layers")) + ", truncated px " +
                      format_value(f.counters.get("transparency/pixels_truncated")) + ", passes " +
                      format_value(f.counters.get("transparency/peeling_passes")));
    const std::uint32_t max_layers =
        *std::max_element(f.layers_per_pixel.begin(), f.layers_per_pixel.end());
    c.depth_complexity = heat_map(f.layers_per_pixel, f.width(), f.height(), max_layers);
    c.depth_complexity_caption = "layers per pixel";
    c.depth_complexity_bar =
        heat_color_bar("transparency layers", max_layers, HeatAxis{"layers per pixel"});
  } else if (f.raytraced) {
    // A ray tracer: the rays each pixel cost, in place of lights per pixel.
    const RaytracedFrame& t = *f.raytraced;
    c.lines.push_back("rays " + format_value(f.counters.get("raytrace/rays_per_pixel")) +
                      "/px; cut: depth " + format_value(double(t.counts.by_depth)) + ", weight " +
                      format_value(double(t.counts.by_weight)));
    const std::uint32_t max_rays = *std::max_element(t.rays.begin(), t.rays.end());
    c.depth_complexity = heat_map(t.rays, f.width(), f.height(), max_rays);
    c.depth_complexity_caption = "rays per pixel";
    c.depth_complexity_bar = heat_color_bar("rays per pixel", max_rays, HeatAxis{"rays"});
  } else {
    c.depth_complexity = heat_map(f.shaded.lights, f.width(), f.height(), max_lights);
    c.depth_complexity_caption = "lights per pixel";
    c.depth_complexity_bar =
        heat_color_bar("lights reaching the pixel", max_lights, HeatAxis{"lights per pixel"});
  }
  c.difference =
      error_heat_map(f.color(), reference.color(), f.width(), f.height(), kErrorHeatFullScale);
  c.difference_caption = "error vs " + r.reference_label;
  c.difference_bar = ramp_color_bar("largest sRGB channel |error| (0..1)", kErrorHeatFullScale);
  return c;
}

}  // namespace

FlagSpec profile_row_flag() {
  return {"profile-row", "Y",
          "with --vary: plot image row Y across the variants (profile.svg, profile.csv)"};
}

bool asks_for_frames(const Args& args) {
  if (args.has("vary")) return true;
  for (const StageDescription& d : frame_stages()) {
    if (d.stage != Stage::cull && d.stage != Stage::visibility && args.has(d.name)) return true;
  }
  return false;
}

int run_vary(const Args& args, bool images) {
  const Scene scene = load_cli_scene(args);
  // Without --vary, a later stage given (--shading phong) varies visibility over --algo.
  const Variation variation =
      parse_variation(args.get("vary").value_or("visibility=" + args.get("algo").value_or("all")));
  if (variation.stage == Stage::visibility && args.has("algo") && args.has("vary")) {
    throw UsageError("--vary visibility=... names the algorithms; --algo is not needed");
  }
  const Recipe base = recipe_from_args(args, variation.stage);
  const ScreenScene screen = build_screen_scene(scene);
  FrameOptions options;
  options.repeat = args.get_int("repeat", kDefaultRepeat, 1, kMaxRepeat);
  options.visibility_options = visibility_options_from_args(args);
  const FrameExperiment e = run_frame_experiment(scene, screen, base, variation, options);

  const auto doc = frame_experiment_json(scene, e);
  int width = 44;
  for (const FrameResult& r : e.results)
    width = std::max(width, int(r.frame.recipe.label().size()) + 2);
  const bool shadows = std::any_of(e.results.begin(), e.results.end(), [](const FrameResult& r) {
    return r.against_reference.shadow.has_value();
  });
  std::cout << std::left << std::setw(width) << "recipe" << std::setw(12) << "shading ms"
            << std::setw(12) << "RMSE" << std::setw(10) << "max step" << std::setw(15)
            << "within 1 step" << (shadows ? "shadow px: acne/aliasing/leak" : "") << "\n";
  for (const FrameResult& r : e.results) {
    std::cout << std::setw(width) << r.frame.recipe.label() << std::setw(12)
              << format_ms(r.frame.surface_time.median_ms + r.frame.shading_time.median_ms +
                           r.frame.transparency_ms)
              << std::setw(12) << format_value(r.against_reference.error.rmse) << std::setw(10)
              << format_value(r.against_reference.error.max_error * 255.0) << std::setw(15)
              << (format_value(100.0 * r.against_reference.error.within_one_step) + " %");
    if (const auto& shadow = r.against_reference.shadow) {
      std::cout << shadow->acne_pixels << " / " << shadow->aliasing_pixels << " / "
                << shadow->leak_pixels;
    }
    std::cout << "\n";
  }
  if (!images) {
    write_json_file(args.require("json"), doc);
    return kExitOk;
  }
  const std::filesystem::path dir = args.require("out");
  std::filesystem::create_directories(dir);
  std::uint32_t max_lights = 1;
  for (const FrameResult& r : e.results) {
    for (std::uint32_t v : r.frame.shaded.lights) max_lights = std::max(max_lights, v);
  }
  std::vector<SheetColumn> columns;
  for (const FrameResult& r : e.results) {
    const Frame& reference =
        *std::find_if(e.references.begin(), e.references.end(),
                      [&](const Frame& f) { return f.recipe.label() == r.reference_label; });
    columns.push_back(column_for(r, reference, max_lights));
    const std::string stem = label_to_file_stem(r.frame.recipe.get(variation.stage));
    write_png(dir / (stem + ".png"), columns.back().image);
    const SheetColumn& c = columns.back();
    write_png(dir / ("error_" + stem + ".png"), with_color_bar(c.difference, *c.difference_bar));
    const char* second = r.against_reference.shadow          ? "shadow_error_"
                         : !r.frame.layers_per_pixel.empty() ? "layers_"
                         : r.frame.raytraced                 ? "rays_"
                                                             : "lights_";
    write_png(dir / (second + stem + ".png"),
              c.depth_complexity_bar ? with_color_bar(c.depth_complexity, *c.depth_complexity_bar)
                                     : c.depth_complexity);
  }
  for (const Frame& reference : e.references) {
    write_png(dir / ("reference_" + label_to_file_stem(reference.recipe.label()) + ".png"),
              reference.image());
  }
  if (args.has("profile-row")) {
    const int row = args.get_int("profile-row", 0, 0, screen.height() - 1);
    std::vector<ProfileLine> lines;
    for (const SheetColumn& c : columns) lines.push_back(row_profile(c.title, c.image, row));
    for (const Frame& reference : e.references)
      lines.push_back(
          row_profile(reference.recipe.label() + " (reference)", reference.image(), row));
    write_profile_csv(dir / "profile.csv", lines);
    write_profile_svg(dir / "profile.svg", scene.source + ": row " + std::to_string(row), lines);
  }
  const std::string heading = scene.source + "  " + std::to_string(screen.width()) + "x" +
                              std::to_string(screen.height()) + ", vary " +
                              describe(variation.stage).name;
  write_png(dir / "contact_sheet.png", make_contact_sheet(heading, columns));
  write_json_file(dir / "stats.json", doc);
  std::cout << "wrote " << (dir / "contact_sheet.png").string() << ", "
            << (dir / "stats.json").string()
            << " and per variant its image, error_* and lights_* heat maps (shadow_error_*, "
               "layers_*, rays_* where the variant casts shadows, blends layers or traces rays)\n";
  return kExitOk;
}

}  // namespace cgw::cli
