// What people read of an experiment: a text table and a contact sheet.
#pragma once

#include <optional>
#include <ostream>
#include <string>
#include <vector>

#include "io/image.h"
#include "measure/visibility_experiment.h"
#include "measure/visualize.h"
#include "scene/scene.h"

namespace cgw {

// The counters that say most about one algorithm: those it sets itself, not the pipeline's.
std::vector<Counter> key_counters(const VisibilityRun& run);

void print_table(std::ostream& out, const VisibilityExperiment& experiment);

// A map under a column's image: its caption, the map, and its colour bar when it has a scale.
struct SheetPanel {
  std::string caption;
  Image8 image;
  std::optional<ColorBar> bar;
};

struct SheetColumn {
  std::string title;
  std::vector<std::string> lines;  // printed under the image
  Image8 image;                    // the result
  Image8 depth_complexity;         // heat map (or another per-pixel count, captioned)
  std::string depth_complexity_caption = "depth complexity";
  std::optional<ColorBar> depth_complexity_bar;
  Image8 difference;  // against the reference
  std::string difference_caption;
  std::optional<ColorBar> difference_bar;
  std::vector<SheetPanel> more;  // further maps under those two (the texture sheet's LOD)
};

// Columns side by side, each image with its name and key numbers under it, then its depth
// complexity heat map, then its difference against the reference, then any further maps, each
// map with its colour bar. Columns wrap into rows so that the sheet stays at most
// kMaxSheetWidth wide (one column a row when a column alone is wider).
inline constexpr int kMaxSheetWidth = 1600;
Image8 make_contact_sheet(const std::string& heading, const std::vector<SheetColumn>& columns);

}  // namespace cgw
