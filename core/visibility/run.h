// Running a registered visibility algorithm the same way everywhere (CLI, bench, GUI, tests):
// resolve its options, run it `repeat` times, keep the last frame and the timings, and add
// the counters every algorithm shares (pipeline counts, pixels covered).
#pragma once

#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "measure/timing.h"
#include "visibility/registry.h"

namespace cgw {

struct VisibilityRun {
  std::string algorithm;
  std::string label;          // how the run was asked for; the algorithm's name unless a variant
  OptionValues options;       // complete, defaults included
  std::string cull = "none";  // the cull stage that ran ahead of it (frame/cull_stage.h)
  VisibilityFrame frame;
  TimingStats time;  // of VisibilityAlgorithm::run() alone, the pipeline excluded
};

// run_visibility in its steps, for a bench that takes turns between algorithms (so that a slow
// spell of a shared machine falls on all of them): the constructor resolves the options, culls
// and prepares the algorithm (untimed; AlgorithmError when a limit or a cull cannot be met);
// run_once() times one run (AlgorithmError when it stops at a limit); finish() returns the last
// frame, the timings and the shared counters, once, with the depth complexity counted where the
// algorithm does not count it (untimed). Not copyable: it points into itself.
class PreparedVisibility {
 public:
  // `cull`: the cull stage ahead of the algorithm ("none", "back+frustum", ...); a "cull" key in
  // `given` is the same stage written as an option, used where `cull` is "none".
  PreparedVisibility(const VisibilityAlgorithmInfo& info, const OptionValues& given,
                     const ScreenScene& scene, const std::string& cull = "none");
  PreparedVisibility(const PreparedVisibility&) = delete;
  PreparedVisibility& operator=(const PreparedVisibility&) = delete;
  double run_once(Trace* trace = nullptr);  // ms
  VisibilityRun finish();

 private:
  VisibilityRun result_;
  std::unique_ptr<VisibilityAlgorithm> algorithm_;
  std::optional<ScreenScene> culled_;
  const ScreenScene* input_ = nullptr;  // culled_ when culling applied, else the caller's scene
  std::size_t culled_back_ = 0;
  bool count_depth_complexity_ = false;  // the algorithm leaves it to finish()
  CounterSet pvs_counters_;
  std::vector<double> samples_;
};

// With a non-null `trace`, the last of the `repeat` runs records its steps into it.
VisibilityRun run_visibility(const VisibilityAlgorithmInfo& info, const OptionValues& given,
                             const ScreenScene& scene, int repeat = 1, Trace* trace = nullptr,
                             const std::string& cull = "none");

}  // namespace cgw
