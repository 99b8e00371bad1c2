// One comparison: several visibility algorithms on one scene, each timed and diffed against the
// family's reference. The CLI's stats/compare, the bench, the GUI and the tests all use it.
#pragma once

#include <string>
#include <vector>

#include "measure/id_difference.h"
#include "pipeline/screen_scene.h"
#include "visibility/run.h"

namespace cgw {

struct VisibilityResult {
  VisibilityRun run;
  IdDifference error;  // against the reference
};

struct VisibilityExperiment {
  std::string reference_name;
  VisibilityFrame reference;              // the reference's frame
  std::vector<VisibilityResult> results;  // in the order asked for
};

// `given` holds options by name; each algorithm receives those it declares. An option that none
// of the algorithms declares is a UsageError. The reference is run once more only when it is
// not among `algorithms`.
VisibilityExperiment run_visibility_experiment(
    const ScreenScene& scene, const std::vector<const VisibilityAlgorithmInfo*>& algorithms,
    const OptionValues& given, int repeat);

// "all" (or empty) -> every registered algorithm; otherwise a comma-separated list of names.
std::vector<const VisibilityAlgorithmInfo*> select_visibility_algorithms(const std::string& list);

}  // namespace cgw
