#include <iostream>
#include <optional>

#include "commands/commands.h"
#include "io/image_io.h"
#include "measure/visualize.h"
#include "report/stats_json.h"
#include "shading/flat_color.h"

namespace cgw::cli {
namespace {

// The per-pixel counter a heat map shows: depth complexity, which every algorithm keeps, or
// one the algorithm adds (kd-tree nodes visited...).
const std::vector<std::uint32_t>& pixel_counter(const VisibilityFrame& frame, const std::string& name) {
  if (name == "depth_complexity") return frame.depth_complexity;
  std::vector<std::string> known = {"depth_complexity"};
  for (const PixelCounterImage& image : frame.pixel_counters) {
    if (image.name == name) return image.values;
    known.push_back(image.name);
  }
  throw UsageError("--heat-counter " + name + ": this algorithm keeps per pixel: " + join(known, ", "));
}

int run_render(const Args& args) {
  const Scene scene = load_cli_scene(args);
  const std::string out = args.require("out");
  const VisibilityAlgorithmInfo& info = VisibilityRegistry::instance().get(args.require("algo"));
  const ScreenScene screen = build_screen_scene(scene);
  const int repeat = args.get_int("repeat", 1, 1, kMaxRepeat);

  std::optional<Trace> trace;
  if (args.has("trace")) trace.emplace(static_cast<std::size_t>(args.get_int(
                             "trace-limit", static_cast<int>(Trace::kDefaultMaxEvents), 1, kMaxTraceEvents)));
  VisibilityExperiment experiment;
  experiment.results.push_back(
      {run_visibility(info, args.algorithm_options(), screen, repeat, trace ? &*trace : nullptr), {}});
  if (args.has("stats")) {
    const VisibilityAlgorithmInfo& reference = VisibilityRegistry::instance().reference();
    experiment.reference_name = reference.name;
    experiment.reference = reference.name == info.name ? experiment.results.front().run.frame
                                                       : run_visibility(reference, {}, screen).frame;
    experiment.results.front().error = compare_ids(experiment.results.front().run.frame, experiment.reference);
  }
  const VisibilityFrame& frame = experiment.results.front().run.frame;

  write_png(out, shade_flat(frame, scene));
  if (auto ids = args.get("ids")) write_uint32_image(*ids, frame.width, frame.height, frame.ids);
  if (auto depth = args.get("depth")) write_float_image(*depth, frame.width, frame.height, frame.depth);
  if (auto heat = args.get("heat")) {
    write_png(*heat, heat_map(pixel_counter(frame, args.get("heat-counter").value_or("depth_complexity")),
                              frame.width, frame.height));
  } else if (args.has("heat-counter")) {
    throw UsageError("--heat-counter chooses what --heat shows; give --heat FILE too");
  }
  if (auto stats = args.get("stats")) write_json_file(*stats, stats_json(scene, screen, experiment));
  if (trace) write_json_file(*args.get("trace"), trace_json(info.name, *trace));
  std::cout << info.name << ": " << frame.width << "x" << frame.height << " in "
            << experiment.results.front().run.time.median_ms << " ms -> " << out << "\n";
  return kExitOk;
}

}  // namespace

Command render_command() {
  return {{"render",
           "Render a scene with one visibility algorithm and write its image (and optionally its "
           "ids, depth, depth-complexity heat map and stats).",
           "--scene F --algo NAME --out color.png [--size WxH] [--ids ids.tif] [--depth d.exr] "
           "[--heat complexity.png [--heat-counter NAME]] [--stats s.json]",
           {scene_flag(),
            {"algo", "NAME", "visibility algorithm (see workbench list)"},
            {"out", "FILE", "colour image (PNG)"},
            size_flag(),
            {"ids", "FILE", "polygon ids, one 32-bit unsigned channel (TIFF); 0 = background"},
            {"depth", "FILE", "window depth in [0,1], one float channel (EXR); 1 = background"},
            {"heat", "FILE", "heat map of a per-pixel counter, depth complexity by default (PNG)"},
            {"heat-counter", "NAME",
             "the counter --heat shows: depth_complexity, or one the algorithm keeps "
             "(raycast-kdtree: nodes_visited, primitives_tested)"},
            {"stats", "FILE", "stats JSON with the error against the reference"},
            {"trace", "FILE", "the algorithm's steps as JSON (bounded, see --trace-limit)"},
            {"trace-limit", "N", "at most N trace steps are kept (default 100000)"},
            repeat_flag(1)},
           true},
          run_render};
}

}  // namespace cgw::cli
