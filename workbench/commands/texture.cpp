// workbench texture: texture filters side by side on a scene, against the truth (the checker's
// closed form where it exists, else supersampled), optionally also against a Gaussian-weighted one.
#include <cmath>
#include <filesystem>
#include <iostream>

#include "commands/commands.h"
#include "io/image_io.h"
#include "measure/visibility_experiment.h"
#include "measure/visualize.h"
#include "report/format.h"
#include "report/summary.h"
#include "report/texture_report.h"
#include "texture/texture_experiment.h"
#include "visibility/registry.h"

namespace cgw::cli {
namespace {

constexpr double kErrorFullScale = 0.25;  // error heat maps: full scale at a quarter of the range

int run_texture(const Args& args) {
  const Scene scene = load_cli_scene(args);
  const std::filesystem::path dir = args.require("out");
  const int repeat = args.get_int("repeat", kDefaultRepeat, 1, kMaxRepeat);
  const int supersample = args.get_int("supersample", kDefaultSupersample, 1, kMaxSupersample);
  const auto choices = parse_texture_choices(args.get("filter").value_or("all"));
  const std::string derivatives_name = args.get("derivatives").value_or("analytic");
  const std::optional<Derivatives> derivatives = derivatives_from_string(derivatives_name);
  if (!derivatives) {
    throw UsageError("--derivatives " + derivatives_name +
                     ": expected analytic, quad_fine or quad_coarse");
  }
  const bool gaussian = args.has("gaussian-truth");
  const Choice visibility =
      parse_choice(VisibilityRegistry::instance(), args.get("visibility").value_or("zbuffer"));
  const TextureExperiment e = run_texture_experiment(scene, choices, supersample, repeat,
                                                     *derivatives, gaussian, visibility);

  std::filesystem::create_directories(dir);
  const Image8 truth = encode_srgb(e.truth.color, e.truth.width, e.truth.height);
  write_png(dir / "truth.png", truth);
  if (e.gaussian_truth) {
    write_png(
        dir / "gaussian_truth.png",
        encode_srgb(e.gaussian_truth->color, e.gaussian_truth->width, e.gaussian_truth->height));
  }
  std::uint32_t max_fetches = 1;
  for (const TextureResult& r : e.results) {
    for (std::uint32_t v : r.frame.fetches) max_fetches = std::max(max_fetches, v);
  }
  std::vector<SheetColumn> columns;
  SheetColumn truth_column;
  truth_column.title = "truth (" + e.truth_label() + ")";
  truth_column.lines = {"time " + format_ms(e.truth.sample_ms) + " ms"};
  truth_column.image = truth;
  truth_column.depth_complexity = heat_map(e.truth.fetches, e.truth.width, e.truth.height);
  truth_column.depth_complexity_caption = "texels fetched (own scale)";
  truth_column.difference = Image8(e.truth.width, e.truth.height);
  truth_column.difference_caption = "no error";
  columns.push_back(std::move(truth_column));
  for (const TextureResult& r : e.results) {
    SheetColumn c;
    c.title = r.choice.label;
    c.lines = {
        "time " + format_ms(r.time.median_ms) + " ms (median of " + std::to_string(r.time.repeat) +
            ")",
        "fetches/sample " + format_value(r.frame.counters.get("texture/texel_fetches_per_sample")),
        "RMSE " + format_value(r.error.rmse) + "  SSIM " + format_value(r.error.ssim)};
    c.image = encode_srgb(r.frame.color, r.frame.width, r.frame.height);
    c.depth_complexity = heat_map(r.frame.fetches, r.frame.width, r.frame.height, max_fetches);
    c.depth_complexity_caption = "texels fetched (scale 0.." + std::to_string(max_fetches) + ")";
    c.difference = error_heat_map(r.frame.color, e.truth.color, r.frame.width, r.frame.height,
                                  kErrorFullScale);
    c.difference_caption = "error vs truth (full scale 0.25)";
    const std::string stem = label_to_file_stem(r.choice.label);
    write_png(dir / (stem + ".png"), c.image);
    write_png(dir / ("fetches_" + stem + ".png"), c.depth_complexity);
    write_png(dir / ("error_" + stem + ".png"), c.difference);
    write_png(dir / ("lod_" + stem + ".png"),
              heat_map(lod_codes(r.frame), r.frame.width, r.frame.height));
    columns.push_back(std::move(c));
  }
  write_png(dir / "contact_sheet.png",
            make_contact_sheet(scene.source + "  " + std::to_string(e.truth.width) + "x" +
                                   std::to_string(e.truth.height) +
                                   " (rows: image, texel fetches, error)",
                               columns));
  nlohmann::ordered_json doc;
  doc["scene"] = scene.source;
  doc["width"] = e.truth.width;
  doc["height"] = e.truth.height;
  doc["truth"] = {{"kind", e.truth_label()},
                  {"supersample_per_axis", supersample},
                  {"time_ms", e.truth.sample_ms},
                  {"closed_form_pixels", e.closed_form_pixels},
                  {"counters", counters_json(e.truth.counters)}};
  if (e.closed_form_pixels > 0)
    doc["truth"]["supersampled_vs_closed_form"] = error_json(e.supersampled_vs_closed_form);
  doc["filters"] = nlohmann::ordered_json::array();
  for (const TextureResult& r : e.results) doc["filters"].push_back(result_json(r));
  write_json_file(dir / "stats.json", doc);
  print_texture_table(std::cout, e.results);
  std::cout << "truth: " << e.truth_label() << "\n";
  if (e.closed_form_pixels > 0) {
    std::cout << "the " << supersample << "x" << supersample
              << " supersampled truth against the closed form: RMSE "
              << format_value(e.supersampled_vs_closed_form.rmse) << ", max "
              << format_value(e.supersampled_vs_closed_form.max_error) << "\n";
  }
  if (e.gaussian_truth) {
    std::cout << "RMSE against the Gaussian-weighted truth (ewa's weight, gauss-alpha 6):\n";
    for (const TextureResult& r : e.results) {
      std::cout << "  " << r.choice.label << " " << format_value(r.error_gaussian->rmse) << "\n";
    }
  }
  std::cout << "wrote " << (dir / "contact_sheet.png").string() << ", "
            << (dir / "stats.json").string()
            << ", truth.png and per filter: image, error_*, fetches_*, lod_*\n";
  return kExitOk;
}

}  // namespace

Command texture_command() {
  return {{"texture",
           "Texture filters side by side on a textured scene: one PNG per filter, error images "
           "against the truth (a checker's closed form, else supersampled), texel-fetch and LOD "
           "heat maps, "
           "a contact sheet and stats.json.",
           "--scene F --out DIR [--filter all|A,B] [--supersample N] [--gaussian-truth] "
           "[--derivatives MODE] "
           "[--visibility NAME] [--repeat N] [--size WxH]",
           {scene_flag(),
            max_texels_flag(),
            {"out", "DIR", "output folder (created if missing; our files in it are overwritten)"},
            {"filter", "LIST",
             "'all' (default) or a comma-separated list of NAME or NAME:OPTION=VALUE, "
             "e.g. trilinear,aniso:max-aniso=4; 'scene' uses each polygon's \"filter\" (else "
             "trilinear)"},
            {"supersample", "N", "truth sub-samples per pixel axis, 1 to 64 (default 16)"},
            {"gaussian-truth", "",
             "also measure every filter against a truth weighted by ewa's Gaussian instead of the "
             "pixel's box"},
            {"derivatives", "MODE",
             "analytic (default, exact at the pixel centre), quad_fine or quad_coarse (2x2-quad "
             "differences, as GPUs)"},
            {"visibility", "NAME",
             "the visibility stage ahead of texturing (default zbuffer; any of workbench list)"},
            repeat_flag(kDefaultRepeat),
            size_flag()},
           false},
          run_texture};
}

}  // namespace cgw::cli
