// The frame recipe from the command line: one flag per stage (--visibility, --shading,
// --illumination, --filter, --interpolation; --algo is the visibility stage's other name, and
// --cull reaches the visibility algorithms as it always has), and --vary STAGE=A,B,C.
#pragma once

#include <optional>
#include <vector>

#include "cli/args.h"
#include "frame/recipe.h"

namespace cgw::cli {

// The stage flags, for a command's spec (`with_visibility`: --visibility too).
std::vector<FlagSpec> stage_flags(bool with_visibility);
FlagSpec vary_flag();

// Every stage given on the command line set in a default recipe (but `skip`: the stage a
// --vary sets, whose flag may hold a list).
Recipe recipe_from_args(const Args& args, std::optional<Stage> skip = std::nullopt);
// The algorithm options given, less `cull` (the recipe's cull stage carries it).
OptionValues visibility_options_from_args(const Args& args);

}  // namespace cgw::cli
