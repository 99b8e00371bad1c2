// The table that compares every pane: one row per measure (time, error, each counter), one
// column per pane, the best value of each row highlighted. Lower is better for nearly all of
// them: less time, fewer differing pixels, less work; higher for PSNR and SSIM ("..psnr_db",
// "..ssim").
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "gui/pane_output.h"

namespace cgw::gui {

struct SummaryRow {
  std::string name;
  std::vector<std::optional<double>> values;  // by pane; empty where the pane lacks the measure
  std::vector<bool> best;                     // by pane; none when all values are equal
};

std::vector<SummaryRow> summary_rows(const std::vector<const PaneOutput*>& panes);
// Marks the lowest values; nothing when fewer than two panes have the measure or all are equal.
std::vector<bool> lowest_values(const std::vector<std::optional<double>>& values);

// The panes' labels for narrow places (table headers, plot points): the parts after the first
// that every pane shares are left out ("flat / illumination phong", "phong / illumination phong"
// -> "flat", "phong"), then short_label(). A missing pane is "-".
std::vector<std::string> distinguishing_labels(const std::vector<const PaneOutput*>& panes);

void draw_summary_table(const std::vector<const PaneOutput*>& panes);

}  // namespace cgw::gui
