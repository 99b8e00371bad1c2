// workbench texture: texture filters side by side on a scene, against the truth (the checker's
// closed form where it exists, else supersampled), optionally also against a Gaussian-weighted one.
#include <cmath>
#include <filesystem>
#include <iostream>

#include "commands/commands.h"
#include "io/image_io.h"
#include "measure/image_measure.h"
#include "measure/visibility_experiment.h"
#include "measure/visualize.h"
#include "report/color_bar_image.h"
#include "report/format.h"
#include "report/summary.h"
#include "report/texture_report.h"
#include "texture/texture_experiment.h"
#include "visibility/registry.h"

namespace cgw::cli {
namespace {

constexpr int kDefaultThresholdSteps = 1;  // errors within one 8-bit step are not marked
constexpr int kMaxThresholdSteps = 64;
constexpr double kOneStep = 1.0 / 255.0;
// Level-of-detail codes (lod_codes()): 1 + 10 lambda, 0 where untextured.
const HeatAxis kLodAxis{"mip level lambda", false, 1.0, 0.1};
const HeatAxis kFetchAxis{"texels per pixel", true};

ImageMeasure rank_by_flag(const Args& args) {
  const std::string name =
      args.get("rank-by").value_or(std::string(to_string(kDefaultImageMeasure)));
  const auto measure = image_measure_from_string(name);
  if (!measure) throw UsageError("--rank-by " + name + ": expected " + image_measure_names());
  return *measure;
}

std::uint32_t largest(const std::vector<std::uint32_t>& values, std::uint32_t at_least) {
  for (std::uint32_t v : values) at_least = std::max(at_least, v);
  return at_least;
}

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
  const ImageMeasure rank_by = rank_by_flag(args);
  const int threshold_steps =
      args.get_int("threshold", kDefaultThresholdSteps, 0, kMaxThresholdSteps);
  const double threshold = threshold_steps * kOneStep;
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
  // One scale for every filter's map, so that equal colours mean equal values across them.
  std::uint32_t max_fetches = 1, max_lod = 1;
  for (const TextureResult& r : e.results) {
    max_fetches = largest(r.frame.fetches, max_fetches);
    max_lod = largest(lod_codes(r.frame), max_lod);
  }
  const ColorBar fetch_bar = heat_color_bar("texel fetches", max_fetches, kFetchAxis);
  const ColorBar lod_bar = heat_color_bar("level of detail", max_lod, kLodAxis);
  const ColorBar error_bar =
      diverging_color_bar("luma: filter - truth (red brighter)", kSignedErrorFullScale);
  const std::string error_caption =
      "signed error vs truth" + (threshold_steps > 0
                                     ? " beyond " + std::to_string(threshold_steps) + " step(s)"
                                     : std::string());
  std::vector<SheetColumn> columns;
  SheetColumn truth_column;
  truth_column.title = "truth (" + e.truth_label() + ")";
  truth_column.lines = {"time " + format_ms(e.truth.sample_ms) + " ms"};
  truth_column.image = truth;
  const std::uint32_t truth_max = largest(e.truth.fetches, 1);
  truth_column.depth_complexity =
      heat_map(e.truth.fetches, e.truth.width, e.truth.height, truth_max, kFetchAxis.log);
  truth_column.depth_complexity_caption = "texels fetched (own scale)";
  truth_column.depth_complexity_bar = heat_color_bar("texel fetches", truth_max, kFetchAxis);
  truth_column.difference = Image8(e.truth.width, e.truth.height);
  truth_column.difference_caption = "no error";
  truth_column.more.push_back(
      {"no level of detail", Image8(e.truth.width, e.truth.height), std::nullopt});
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
    c.depth_complexity =
        heat_map(r.frame.fetches, r.frame.width, r.frame.height, max_fetches, kFetchAxis.log);
    c.depth_complexity_caption = "texel fetches";
    c.depth_complexity_bar = fetch_bar;
    c.difference = signed_error_map(signed_luma_errors(r.frame.color, e.truth.color),
                                    kSignedErrorFullScale, threshold, c.image, e.truth.textured);
    c.difference_caption = error_caption;
    c.difference_bar = error_bar;
    c.more.push_back(
        {"level of detail",
         heat_map(lod_codes(r.frame), r.frame.width, r.frame.height, max_lod, kLodAxis.log),
         lod_bar});
    const std::string stem = label_to_file_stem(r.choice.label);
    write_png(dir / (stem + ".png"), c.image);
    write_png(dir / ("fetches_" + stem + ".png"), with_color_bar(c.depth_complexity, fetch_bar));
    write_png(dir / ("error_" + stem + ".png"), with_color_bar(c.difference, error_bar));
    write_png(dir / ("lod_" + stem + ".png"), with_color_bar(c.more.front().image, lod_bar));
    columns.push_back(std::move(c));
  }
  write_png(dir / "contact_sheet.png",
            make_contact_sheet(scene.source + "  " + std::to_string(e.truth.width) + "x" +
                                   std::to_string(e.truth.height) +
                                   " (under each image: texel fetches, signed error, level of "
                                   "detail)",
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
  print_texture_table(std::cout, e.results, "filter", rank_by);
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
  return {
      {"texture",
       "Texture filters side by side on a textured scene: one PNG per filter, signed error "
       "images against the truth (a checker's closed form, else supersampled), texel-fetch and LOD "
       "heat maps, "
       "a contact sheet and stats.json.",
       "--scene F --out DIR [--filter all|A,B] [--supersample N] [--gaussian-truth] "
       "[--derivatives MODE] [--rank-by rmse|psnr|ssim|max] [--threshold STEPS] "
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
        {"rank-by", "MEASURE",
         "the measure the printed table ranks the filters by: rmse (default), psnr, ssim or "
         "max"},
        {"threshold", "STEPS",
         "signed error maps: errors within this many 8-bit steps are left unmarked, 0 to 64 "
         "(default 1)"},
        repeat_flag(kDefaultRepeat),
        size_flag()},
       false},
      run_texture};
}

}  // namespace cgw::cli
