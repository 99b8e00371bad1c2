#include "commands/recipe_args.h"

namespace cgw::cli {

std::vector<FlagSpec> stage_flags(bool with_visibility) {
  std::vector<FlagSpec> flags;
  for (const StageDescription& d : frame_stages()) {
    if (d.stage == Stage::cull) continue;  // --cull, taken with the algorithm options (args.cpp)
    if (d.stage == Stage::visibility && !with_visibility) continue;
    flags.push_back({d.name, "NAME",
                     d.summary + ": " + join(stage_values(d.stage), ", ") + " (default " +
                         d.default_value + ")"});
  }
  return flags;
}

FlagSpec vary_flag() {
  return {"vary", "STAGE=A,B",
          "vary one stage of the frame, the others fixed, e.g. shading=flat,gouraud,phong; each "
          "variant is "
          "measured against the shading reference (exact) of its recipe"};
}

Recipe recipe_from_args(const Args& args, std::optional<Stage> skip) {
  Recipe recipe;
  if (args.has("visibility") && args.has("algo")) {
    throw UsageError("--algo is another name for --visibility; give one of them");
  }
  for (const StageDescription& d : frame_stages()) {
    if (d.stage == Stage::cull || d.stage == skip) continue;
    if (auto value = args.get(d.name)) recipe.set(d.stage, *value);
  }
  if (auto algo = args.get("algo"); algo && skip != Stage::visibility)
    recipe.set(Stage::visibility, *algo);
  const OptionValues& given = args.algorithm_options();
  if (auto it = given.find("cull"); it != given.end()) recipe.set(Stage::cull, it->second);
  return recipe;
}

OptionValues visibility_options_from_args(const Args& args) {
  OptionValues options = args.algorithm_options();
  options.erase("cull");
  return options;
}

}  // namespace cgw::cli
