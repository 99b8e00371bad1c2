// The cull stage, ahead of visibility: what may be dropped before any algorithm looks at the
// scene (docs/acceleration.md). A recipe's cull stage is "none" or members joined by '+'
// ("back+frustum+point-pvs"); it reaches the visibility algorithm as its `cull` option.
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
