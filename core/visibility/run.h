// Running a registered visibility algorithm the same way everywhere (CLI, bench, GUI, tests):
// resolve its options, run it `repeat` times, keep the last frame and the timings, and add
// the counters every algorithm shares (pipeline counts, pixels covered).
#pragma once

#include <string>

#include "measure/timing.h"
#include "visibility/registry.h"

namespace cgw {

struct VisibilityRun {
  std::string algorithm;
  std::string label;     // how the run was asked for; the algorithm's name unless a variant
  OptionValues options;  // complete, defaults included
  VisibilityFrame frame;
  TimingStats time;      // of VisibilityAlgorithm::run() alone, the pipeline excluded
};

// With a non-null `trace`, the last of the `repeat` runs records its steps into it.
VisibilityRun run_visibility(const VisibilityAlgorithmInfo& info, const OptionValues& given,
                             const ScreenScene& scene, int repeat = 1, Trace* trace = nullptr);

}  // namespace cgw
