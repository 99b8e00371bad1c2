// workbench texture: texture filters side by side on a scene, against the supersampled truth.
#include <cmath>
#include <filesystem>
#include <iomanip>
#include <iostream>

#include "commands/commands.h"
#include "io/image_io.h"
#include "measure/visibility_experiment.h"
#include "measure/visualize.h"
#include "report/format.h"
#include "report/summary.h"
#include "texture/texture_experiment.h"

namespace cgw::cli {
namespace {

constexpr double kErrorFullScale = 0.25;  // error heat maps: full scale at a quarter of the range

std::vector<std::uint32_t> lod_codes(const TexturedFrame& f) {
  // Level of detail in tenths, 1 added so that level 0 is not black (black = no sample).
  std::vector<std::uint32_t> out(f.lod.size(), 0);
  for (std::size_t k = 0; k < out.size(); ++k) {
    if (f.textured[k]) out[k] = 1 + static_cast<std::uint32_t>(std::lround(10.0 * std::max(0.0f, f.lod[k])));
  }
  return out;
}

nlohmann::ordered_json counters_json(const CounterSet& counters) {
  nlohmann::ordered_json out = nlohmann::ordered_json::object();
  for (const Counter& c : counters.all()) out[c.name] = c.value;
  return out;
}

nlohmann::ordered_json result_json(const TextureResult& r) {
  nlohmann::ordered_json j;
  j["label"] = r.choice.label;
  j["filter"] = r.choice.filter;
  j["options"] = r.choice.options;
  j["time_ms"] = {{"median", r.time.median_ms}, {"min", r.time.min_ms}, {"max", r.time.max_ms},
                  {"repeat", r.time.repeat}};
  j["ns_per_sample"] = r.ns_per_sample;
  j["error"] = {{"pixels", r.error.pixels}, {"rmse", r.error.rmse},
                {"psnr_db", std::isfinite(r.error.psnr_db) ? nlohmann::ordered_json(r.error.psnr_db) : nullptr},
                {"max", r.error.max_error}, {"ssim", r.error.ssim},
                {"within_one_8bit_step", r.error.within_one_step}};
  j["counters"] = counters_json(r.frame.counters);
  return j;
}

void print_texture_table(std::ostream& out, const TextureExperiment& e) {
  out << std::left << std::setw(34) << "filter" << std::right << std::setw(10) << "ns/sample" << std::setw(10)
      << "fetches" << std::setw(12) << "memory KiB" << std::setw(9) << "RMSE" << std::setw(9) << "PSNR"
      << std::setw(8) << "max" << std::setw(8) << "SSIM" << "\n";
  out << std::fixed;
  for (const TextureResult& r : e.results) {
    out << std::left << std::setw(34) << r.choice.label << std::right << std::setprecision(1) << std::setw(10)
        << r.ns_per_sample << std::setw(10) << r.frame.counters.get("texture/texel_fetches_per_sample")
        << std::setprecision(0) << std::setw(12) << r.frame.counters.get("texture/memory_bytes") / 1024.0
        << std::setprecision(4) << std::setw(9) << r.error.rmse << std::setprecision(2) << std::setw(9)
        << r.error.psnr_db << std::setprecision(3) << std::setw(8) << r.error.max_error << std::setw(8)
        << r.error.ssim << "\n";
  }
  out << std::defaultfloat;
}

int run_texture(const Args& args) {
  const Scene scene = load_cli_scene(args);
  const std::filesystem::path dir = args.require("out");
  const int repeat = args.get_int("repeat", kDefaultRepeat, 1, kMaxRepeat);
  const int supersample = args.get_int("supersample", kDefaultSupersample, 1, kMaxSupersample);
  const auto choices = parse_texture_choices(args.get("filter").value_or("all"));
  const TextureExperiment e = run_texture_experiment(scene, choices, supersample, repeat);

  std::filesystem::create_directories(dir);
  const Image8 truth = encode_srgb(e.truth.color, e.truth.width, e.truth.height);
  write_png(dir / "truth.png", truth);
  std::uint32_t max_fetches = 1;
  for (const TextureResult& r : e.results) {
    for (std::uint32_t v : r.frame.fetches) max_fetches = std::max(max_fetches, v);
  }
  std::vector<SheetColumn> columns;
  columns.push_back({"truth (" + std::to_string(supersample) + "x" + std::to_string(supersample) + " samples)",
                     {"time " + format_ms(e.truth.sample_ms) + " ms"}, truth,
                     heat_map(e.truth.fetches, e.truth.width, e.truth.height), Image8(e.truth.width, e.truth.height),
                     "no error"});
  for (const TextureResult& r : e.results) {
    SheetColumn c;
    c.title = r.choice.label;
    c.lines = {"time " + format_ms(r.time.median_ms) + " ms (median of " + std::to_string(r.time.repeat) + ")",
               "fetches/sample " + format_value(r.frame.counters.get("texture/texel_fetches_per_sample")),
               "RMSE " + format_value(r.error.rmse) + "  SSIM " + format_value(r.error.ssim)};
    c.image = encode_srgb(r.frame.color, r.frame.width, r.frame.height);
    c.depth_complexity = heat_map(r.frame.fetches, r.frame.width, r.frame.height, max_fetches);
    c.difference = error_heat_map(r.frame.color, e.truth.color, r.frame.width, r.frame.height, kErrorFullScale);
    c.difference_caption = "error vs truth (full scale 0.25)";
    const std::string stem = label_to_file_stem(r.choice.label);
    write_png(dir / (stem + ".png"), c.image);
    write_png(dir / ("fetches_" + stem + ".png"), c.depth_complexity);
    write_png(dir / ("error_" + stem + ".png"), c.difference);
    write_png(dir / ("lod_" + stem + ".png"), heat_map(lod_codes(r.frame), r.frame.width, r.frame.height));
    columns.push_back(std::move(c));
  }
  write_png(dir / "contact_sheet.png",
            make_contact_sheet(scene.source + "  " + std::to_string(e.truth.width) + "x" +
                                   std::to_string(e.truth.height) + " (rows: image, texel fetches, error)",
                               columns));
  nlohmann::ordered_json doc;
  doc["scene"] = scene.source;
  doc["width"] = e.truth.width;
  doc["height"] = e.truth.height;
  doc["truth"] = {{"supersample_per_axis", supersample}, {"time_ms", e.truth.sample_ms},
                  {"counters", counters_json(e.truth.counters)}};
  doc["filters"] = nlohmann::ordered_json::array();
  for (const TextureResult& r : e.results) doc["filters"].push_back(result_json(r));
  write_json_file(dir / "stats.json", doc);
  print_texture_table(std::cout, e);
  std::cout << "wrote " << (dir / "contact_sheet.png").string() << ", " << (dir / "stats.json").string()
            << ", truth.png and per filter: image, error_*, fetches_*, lod_*\n";
  return kExitOk;
}

}  // namespace

Command texture_command() {
  return {{"texture",
           "Texture filters side by side on a textured scene: one PNG per filter, error images "
           "against the supersampled truth, texel-fetch and LOD heat maps, a contact sheet and stats.json.",
           "--scene F --out DIR [--filter all|A,B] [--supersample N] [--repeat N] [--size WxH]",
           {scene_flag(),
            {"out", "DIR", "output folder (created if missing; our files in it are overwritten)"},
            {"filter", "LIST",
             "'all' (default) or a comma-separated list of NAME or NAME:OPTION=VALUE, "
             "e.g. trilinear,aniso:max-aniso=4"},
            {"supersample", "N", "truth sub-samples per pixel axis, 1 to 64 (default 16)"},
            repeat_flag(kDefaultRepeat),
            size_flag()},
           false},
          run_texture};
}

}  // namespace cgw::cli
