#include <iostream>

#include "commands/commands.h"
#include "commands/recipe_args.h"
#include "commands/vary.h"
#include "report/stats_json.h"
#include "report/summary.h"

namespace cgw::cli {
namespace {

int run_stats(const Args& args) {
  if (asks_for_frames(args)) return run_vary(args, false);
  const Scene scene = load_cli_scene(args);
  const std::string json_path = args.require("json");
  const auto algorithms = parse_visibility_choices(args.get("algo").value_or("all"));
  const ScreenScene screen = build_screen_scene(scene);
  const int repeat = args.get_int("repeat", kDefaultRepeat, 1, kMaxRepeat);
  const VisibilityExperiment experiment =
      run_visibility_experiment(screen, algorithms, args.algorithm_options(), repeat);
  write_json_file(json_path, stats_json(scene, screen, experiment));
  print_table(std::cout, experiment);
  return kExitOk;
}

}  // namespace

Command stats_command() {
  Command c{{"stats",
             "Run visibility algorithms on a scene and dump, per algorithm, its counters, its time "
             "(median, min, max over --repeat runs) and its error against the reference.",
             "--scene F --json out.json [--algo all|A,B] [--repeat N] [--size WxH]",
             {scene_flag(),
              max_texels_flag(),
              {"json", "FILE", "where to write the stats JSON (docs/stats-format.md)", true},
              {"algo", "LIST",
               "'all' (default) or a comma-separated list of NAME or NAME:OPTION=VALUE variants, "
               "e.g. zbuffer,zbuffer:depth-format=fixed16"},
              repeat_flag(kDefaultRepeat),
              size_flag(),
              vary_flag()},
             true},
            run_stats};
  const std::vector<FlagSpec> stages = stage_flags(true);
  c.spec.flags.insert(c.spec.flags.end(), stages.begin(), stages.end());
  return c;
}

}  // namespace cgw::cli
