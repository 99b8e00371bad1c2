// What people read of an experiment: a text table and a contact sheet.
#pragma once

#include <ostream>
#include <string>
#include <vector>

#include "io/image.h"
#include "measure/visibility_experiment.h"
#include "scene/scene.h"

namespace cgw {

// The counters that say most about one algorithm: those it sets itself, not the pipeline's.
std::vector<Counter> key_counters(const VisibilityRun& run);

void print_table(std::ostream& out, const VisibilityExperiment& experiment);

struct SheetColumn {
  std::string title;
  std::vector<std::string> lines;  // printed under the image
  Image8 image;                    // the result
  Image8 depth_complexity;         // heat map (or another per-pixel count, captioned)
  std::string depth_complexity_caption = "depth complexity";
  Image8 difference;  // against the reference
  std::string difference_caption;
};

// Columns side by side: each image with its name and key numbers under it, then its depth
// complexity heat map, then its difference against the reference.
Image8 make_contact_sheet(const std::string& heading, const std::vector<SheetColumn>& columns);

}  // namespace cgw
