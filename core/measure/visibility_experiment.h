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

// One algorithm with some of its options fixed, e.g. "zbuffer:depth-format=fixed16", so that
// variants of one algorithm can stand side by side.
struct VisibilityChoice {
  const VisibilityAlgorithmInfo* info = nullptr;
  OptionValues options;       // fixed by the choice; they win over the experiment-wide options
  std::string label;          // the text that named it: "zbuffer" or "zbuffer:depth-format=fixed16"
  std::string cull = "none";  // the cull stage ahead of it ("zbuffer:cull=back" writes it)
};

// The exact algorithm that stands in for the reference when the reference did not run with its
// defaults but it did, or when the scene has more polygons than brute force handles quickly.
inline constexpr const char* kReferenceStandIn = "raycast-kdtree";
inline constexpr std::size_t kBruteForceReferenceLimit = 20'000;

// `given` holds experiment-wide options by name; each algorithm receives those it declares. An
// option that none of the algorithms declares is a UsageError. The reference is run once more
// only when it is not among the choices with its default options.
VisibilityExperiment run_visibility_experiment(const ScreenScene& scene,
                                               const std::vector<VisibilityChoice>& choices,
                                               const OptionValues& given, int repeat);
VisibilityExperiment run_visibility_experiment(
    const ScreenScene& scene, const std::vector<const VisibilityAlgorithmInfo*>& algorithms,
    const OptionValues& given, int repeat);

// "all" (or empty) -> every registered algorithm; otherwise a comma-separated list of "all",
// NAME or NAME:OPTION=VALUE[:OPTION=VALUE...]; OPTION "cull" is the cull stage ahead of it.
// Unknown names and options are UsageErrors.
std::vector<VisibilityChoice> parse_visibility_choices(const std::string& list);
std::vector<const VisibilityAlgorithmInfo*> select_visibility_algorithms(const std::string& list);

// A label as a file-name part: "zbuffer:depth-format=fixed16" -> "zbuffer_depth-format-fixed16".
std::string label_to_file_stem(const std::string& label);

}  // namespace cgw
