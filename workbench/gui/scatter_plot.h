// Speed against error: each pane (and each row of a bench run's JSON) is a point at its time and
// its fraction of pixels differing from the reference; the Pareto front (nothing else is both
// faster and more accurate) is joined. Drawn with ImGui's draw lists, no plotting library.
#pragma once

#include <imgui.h>

#include <filesystem>
#include <string>
#include <vector>

namespace cgw::gui {

struct ScatterPoint {
  std::string label;
  std::string scene;
  double time_ms = 0.0;
  double error_fraction = 0.0;
  bool from_bench = false;
};

// The rows of `workbench bench`'s bench.json that ran. Throws std::runtime_error naming the file.
std::vector<ScatterPoint> load_bench_points(const std::filesystem::path& path);

// Indices of the points on the Pareto front, by increasing time: each is strictly more accurate
// than every faster point (ties in time: the more accurate one only).
std::vector<std::size_t> pareto_front(const std::vector<ScatterPoint>& points);

// What the y axis measures: the share of pixels differing (visibility's ids, shown in percent),
// or an image error such as RMSE (texture and shading panes: a pixel a step off is not a pixel
// wrong, so counting pixels would rank nearest above EWA).
struct ErrorAxis {
  std::string caption = "pixels differing from the reference";
  bool percent = true;
};

void draw_scatter_plot(const std::vector<ScatterPoint>& points, ImVec2 size,
                       const ErrorAxis& axis = {});

}  // namespace cgw::gui
