// The one interface of the visibility family: given the scene in window space, say which
// polygon is seen at each pixel centre. Everything that colours a pixel happens afterwards,
// the same way for every algorithm.
#pragma once

#include <functional>
#include <memory>
#include <stdexcept>
#include <string>
#include <vector>

#include "common/options.h"
#include "pipeline/screen_scene.h"
#include "visibility/frame.h"
#include "visibility/trace.h"

namespace cgw {

class VisibilityAlgorithm {
 public:
  virtual ~VisibilityAlgorithm() = default;
  // Fills ids, depth, depth_complexity (unless the info says it does not count it) and the
  // algorithm's counters. Must follow the shared sampling rule (raster/sampling.h). The
  // pipeline's counts are added by run_visibility().
  // `trace` is null unless a trace was asked for; then the algorithm records its steps in it.
  virtual VisibilityFrame run(const ScreenScene& scene, Trace* trace) const = 0;
  // One-time set-up that should not be timed (a GL context, JIT-compiled shaders), called by
  // run_visibility() before the timed runs.
  virtual void prepare(const ScreenScene& /*scene*/) const {}
};

// An algorithm stopped because it hit one of its explicit limits (max splits, max recursion...)
// or met input it is defined to refuse (the textbook painter on a cycle). The message names the
// limit or the polygons, and the option that changes it.
class AlgorithmError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

struct VisibilityAlgorithmInfo {
  std::string name;     // registry key, as typed on the command line
  std::string summary;  // one line for `list`
  bool is_reference = false;
  // Exact: every depth decision is made in double precision at the pixel centre (ties to the
  // lower id), so the id buffer must equal the reference's on ANY scene, random ones included.
  // Inexact algorithms (low-precision depth formats) must still match on the shipped scenes
  // where the docs say so; elsewhere their difference is a measured property.
  bool exact = true;
  std::vector<OptionSpec> options = {};
  // Receives options already checked and completed with defaults by resolve_options().
  std::function<std::unique_ptr<VisibilityAlgorithm>(const OptionValues&)> create = {};
  // An outside implementation (OpenGL) run for comparison: it follows its own conventions, so
  // its differences are measured and documented, never owed.
  bool independent_peer = false;
  // False for an algorithm whose own work does not meet every polygon at a sample (a ray that
  // stops at its nearest hit): run() leaves depth_complexity at 0 and run_visibility() fills it
  // with count_depth_complexity() afterwards, outside the timed runs, so that it means the same
  // for every algorithm and the algorithm's time stays its own work.
  bool counts_depth_complexity = true;
};

}  // namespace cgw
