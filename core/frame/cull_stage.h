// The cull stage, ahead of visibility: what may be dropped before any algorithm looks at the
// scene (docs/acceleration.md). A recipe's cull stage is "none" or members joined by '+'
// ("back+frustum+point-pvs"); run_visibility() culls the screen scene by it before the algorithm
// is prepared, so no algorithm knows of culling. "zbuffer:cull=back" stays a way to write it.
#pragma once

#include <string>
#include <vector>

#include "common/options.h"
#include "family/registry.h"

namespace cgw {

struct CullStageInfo {
  std::string name;
  std::string summary;
  bool is_reference = false;
  std::vector<OptionSpec> options = {};
};

using CullRegistry = Registry<CullStageInfo>;

// Checks "none" or NAME+NAME... against the registry (UsageError naming the valid ones) and
// returns it as the visibility stage's `cull` option takes it.
std::string parse_cull_stage(const std::string& text);

}  // namespace cgw
