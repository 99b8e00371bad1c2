// Speed against error: each pane (and each row of a bench run's JSON) is a point at its time and
// its error: for texture and shading panes the image measure chosen (RMSE by default, PSNR, SSIM
// or the largest error: measure/image_measure.h), the same the summary ranks by; for visibility
// panes the fraction of pixels differing from the reference. The Pareto front (nothing else is
// both faster and more accurate) is joined. Drawn with ImGui's draw lists, no plotting library.
#pragma once

#include <imgui.h>

#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include "gui/pane_output.h"
#include "measure/image_measure.h"

namespace cgw::gui {

struct ScatterPoint {
  std::string label;
  std::string scene;
  double time_ms = 0.0;
  double error = 0.0;  // the axis's measure (a bench row: its error fraction)
  bool from_bench = false;
  CounterSet counters;  // a bench row's (texture/rmse, texture/psnr_db ...)
};

// The rows of `workbench bench`'s bench.json that ran. Throws std::runtime_error naming the file.
std::vector<ScatterPoint> load_bench_points(const std::filesystem::path& path);

// Indices of the points on the Pareto front, by increasing time: each is strictly more accurate
// than every faster point (ties in time: the more accurate one only). More accurate is a lower
// error, or a higher one where `higher_is_better` (PSNR, SSIM).
std::vector<std::size_t> pareto_front(const std::vector<ScatterPoint>& points,
                                      bool higher_is_better = false);

// What the y axis measures: the share of pixels differing (visibility's ids, shown in percent),
// or an image measure such as RMSE (texture and shading panes: a pixel a step off is not a pixel
// wrong, so counting pixels would rank nearest above EWA). The better end is at the bottom.
struct ErrorAxis {
  std::string caption = "pixels differing from the reference";
  bool percent = true;
  bool higher_is_better = false;  // PSNR, SSIM: the axis runs from the lowest value at the top
};

// The axis for these panes and each pane's value on it: `measure` where every pane that has a
// result measures an image error (texture, shading), else the fraction of pixels differing.
struct PaneErrors {
  ErrorAxis axis;
  bool by_measure = false;
  std::vector<std::optional<double>> values;  // by pane; empty where a pane has no result
};
PaneErrors pane_errors(const std::vector<const PaneOutput*>& panes, ImageMeasure measure);

void draw_scatter_plot(const std::vector<ScatterPoint>& points, ImVec2 size,
                       const ErrorAxis& axis = {});

}  // namespace cgw::gui
