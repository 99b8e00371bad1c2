// The table that compares every pane: one row per measure (time, error, each counter), one
// column per pane, the best value of each row highlighted. Lower is better for nearly all of
// them: less time, fewer differing pixels, less work; higher for PSNR and SSIM ("..psnr_db",
// "..ssim"). Panes measuring an image error (texture, shading) are ranked by the image measure
// chosen (measure/image_measure.h, RMSE by default): its row comes right after the time, as the
// plot's axis; their count of pixels beyond one step is shown unmarked.
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "gui/pane_output.h"
#include "measure/image_measure.h"

namespace cgw::gui {

struct SummaryRow {
  std::string name;
  std::vector<std::optional<double>> values;  // by pane; empty where the pane lacks the measure
  std::vector<bool> best;                     // by pane; none when all values are equal
};

std::vector<SummaryRow> summary_rows(const std::vector<const PaneOutput*>& panes,
                                     ImageMeasure measure = kDefaultImageMeasure);
// Marks the lowest values; nothing when fewer than two panes have the measure or all are equal.
std::vector<bool> lowest_values(const std::vector<std::optional<double>>& values);

// The panes' labels for narrow places (table headers, plot points): the parts after the first
// that every pane shares are left out ("flat / illumination phong", "phong / illumination phong"
// -> "flat", "phong"), then short_label(). A missing pane is "-".
std::vector<std::string> distinguishing_labels(const std::vector<const PaneOutput*>& panes);

// What a row of the summary table (or a counter of a pane's table) measures, for its tooltip:
// the counter's unit, meaning and keepers from core/measure/counter_descriptions.h, or the
// table's own rows (time, pixels differing); empty for a name nothing describes.
std::string measure_help(const std::string& row);
// Shows measure_help(row) as the tooltip of the last item drawn, while it is hovered.
void measure_tooltip(const std::string& row);

void draw_summary_table(const std::vector<const PaneOutput*>& panes,
                        ImageMeasure measure = kDefaultImageMeasure);

}  // namespace cgw::gui
