// compare/stats --vary STAGE=A,B,C: one stage of the frame recipe varied, the others fixed
// (given by their own flags), each variant against the shading reference of its recipe.
#pragma once

#include "cli/args.h"

namespace cgw::cli {

// `images`: write each variant's image, error and lights heat maps and a contact sheet into
// --out (compare); otherwise only the JSON to --json (stats).
int run_vary(const Args& args, bool images);
// --vary, or a stage after visibility given (--shading phong): frames by recipe, not the
// visibility experiment.
bool asks_for_frames(const Args& args);
FlagSpec profile_row_flag();

}  // namespace cgw::cli
