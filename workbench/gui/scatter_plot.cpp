#include "gui/scatter_plot.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <nlohmann/json.hpp>
#include <numeric>
#include <stdexcept>
#include <system_error>

#include "io/file_guard.h"

namespace cgw::gui {
namespace {

constexpr float kMargin = 44.0f;     // room for the axis labels
constexpr double kMinTimeMs = 1e-4;  // log axis: times below this are drawn at it
constexpr std::size_t kMaxLabels = 24;
constexpr double kMinDecades = 0.5;  // narrowest time axis
constexpr ImU32 kPaneColor = IM_COL32(255, 200, 40, 255);
constexpr ImU32 kBenchColor = IM_COL32(90, 160, 255, 220);
constexpr ImU32 kFrontColor = IM_COL32(255, 90, 90, 255);
constexpr ImU32 kAxisColor = IM_COL32(200, 200, 200, 255);

}  // namespace

std::vector<ScatterPoint> load_bench_points(const std::filesystem::path& path) {
  std::error_code status_error;
  if (!std::filesystem::is_regular_file(path, status_error)) {
    throw std::runtime_error(path.string() + ": not a regular file");
  }
  note_input_file(path);
  std::ifstream in(path);
  if (!in) throw std::runtime_error(path.string() + ": cannot read file");
  nlohmann::json doc;
  try {
    doc = nlohmann::json::parse(in);
  } catch (const nlohmann::json::exception& e) {
    throw std::runtime_error(path.string() + ": not JSON (" + e.what() + ")");
  }
  if (!doc.contains("rows") || !doc["rows"].is_array()) {
    throw std::runtime_error(path.string() + ": no \"rows\" array; is it a bench.json?");
  }
  std::vector<ScatterPoint> points;
  for (const auto& row : doc["rows"]) {
    if (!row.value("ran", false) || !row.contains("time_ms") || !row.contains("error")) continue;
    points.push_back({row.value("algorithm", std::string("?")),
                      row.value("scene", std::string("?")), row["time_ms"].value("median", 0.0),
                      row["error"].value("fraction", 0.0), true});
  }
  return points;
}

std::vector<std::size_t> pareto_front(const std::vector<ScatterPoint>& points) {
  std::vector<std::size_t> order(points.size());
  std::iota(order.begin(), order.end(), 0);
  std::sort(order.begin(), order.end(), [&](std::size_t a, std::size_t b) {
    if (points[a].time_ms != points[b].time_ms) return points[a].time_ms < points[b].time_ms;
    return points[a].error_fraction < points[b].error_fraction;
  });
  std::vector<std::size_t> front;
  for (std::size_t k : order) {
    if (front.empty() || points[k].error_fraction < points[front.back()].error_fraction)
      front.push_back(k);
  }
  return front;
}

void draw_scatter_plot(const std::vector<ScatterPoint>& points, ImVec2 size,
                       const ErrorAxis& axis) {
  ImGui::InvisibleButton("scatter", size);
  ImDrawList* draw = ImGui::GetWindowDrawList();
  const ImVec2 p0 = ImGui::GetItemRectMin(), p1 = ImGui::GetItemRectMax();
  const ImVec2 a{p0.x + kMargin, p0.y + 8.0f}, b{p1.x - 8.0f, p1.y - kMargin};
  draw->AddRect(a, b, kAxisColor);
  if (points.empty()) {
    draw->AddText({a.x + 8.0f, a.y + 8.0f}, kAxisColor, "no results yet");
    return;
  }
  double t_lo = 1e300, t_hi = -1e300, e_hi = 0.0;
  for (const ScatterPoint& p : points) {
    const double t = std::log10(std::max(p.time_ms, kMinTimeMs));
    t_lo = std::min(t_lo, t);
    t_hi = std::max(t_hi, t);
    e_hi = std::max(e_hi, p.error_fraction);
  }
  // Padded so that no point sits on the frame; at least kMinDecades wide.
  const double pad = std::max((t_hi - t_lo) * 0.1, (kMinDecades - (t_hi - t_lo)) / 2.0);
  t_lo -= pad;
  t_hi += pad;
  if (e_hi <= 0.0) e_hi = 0.01;
  e_hi *= 1.1;
  const auto to_screen = [&](const ScatterPoint& p) {
    const double t = std::log10(std::max(p.time_ms, kMinTimeMs));
    const double u = (t - t_lo) / (t_hi - t_lo), v = p.error_fraction / e_hi;
    return ImVec2{a.x + static_cast<float>(u) * (b.x - a.x),
                  b.y - static_cast<float>(v) * (b.y - a.y)};
  };
  char text[64];
  // Ticks at 1, 2 and 5 times each power of ten inside the range.
  for (double decade = std::floor(t_lo); decade <= t_hi; decade += 1.0) {
    for (const double mantissa : {1.0, 2.0, 5.0}) {
      const double t = decade + std::log10(mantissa);
      if (t < t_lo || t > t_hi) continue;
      const float x = a.x + static_cast<float>((t - t_lo) / (t_hi - t_lo)) * (b.x - a.x);
      draw->AddLine({x, b.y}, {x, b.y + 4.0f}, kAxisColor);
      std::snprintf(text, sizeof text, "%g", std::pow(10.0, t));
      draw->AddText({x - 8.0f, b.y + 6.0f}, kAxisColor, text);
    }
  }
  if (axis.percent) {
    std::snprintf(text, sizeof text, "%.2g%%", e_hi * 100.0);
  } else {
    std::snprintf(text, sizeof text, "%.2g", e_hi);
  }
  draw->AddText({p0.x + 2.0f, a.y}, kAxisColor, text);
  draw->AddText({p0.x + 2.0f, b.y - 14.0f}, kAxisColor, axis.percent ? "0%" : "0");
  const std::string caption = "time per frame (ms, log)  vs  " + axis.caption;
  draw->AddText({a.x + 4.0f, b.y + 22.0f}, kAxisColor, caption.c_str());

  // One front for the panes and one for the bench rows: they are different experiments.
  for (const bool bench : {false, true}) {
    std::vector<ScatterPoint> subset;
    for (const ScatterPoint& p : points) {
      if (p.from_bench == bench) subset.push_back(p);
    }
    const std::vector<std::size_t> front = pareto_front(subset);
    for (std::size_t k = 1; k < front.size(); ++k) {
      draw->AddLine(to_screen(subset[front[k - 1]]), to_screen(subset[front[k]]), kFrontColor,
                    2.0f);
    }
  }
  // Panes first, so their labels win over the bench's; a label that would overlap one already
  // drawn is left to the tooltip.
  std::vector<ImVec4> taken;
  for (const bool bench : {false, true}) {
    for (const ScatterPoint& p : points) {
      if (p.from_bench != bench) continue;
      const ImVec2 at = to_screen(p);
      const ImU32 color = bench ? kBenchColor : kPaneColor;
      draw->AddCircleFilled(at, bench ? 3.0f : 5.0f, color);
      const ImVec2 text_size = ImGui::CalcTextSize(p.label.c_str());
      // Right of the point, or left of it where the frame would cut the label.
      const float left = at.x + 6.0f + text_size.x > b.x ? at.x - 6.0f - text_size.x : at.x + 6.0f;
      const ImVec4 box{left, at.y - 7.0f, left + text_size.x, at.y - 7.0f + text_size.y};
      const bool overlaps = std::any_of(taken.begin(), taken.end(), [&](const ImVec4& t) {
        return box.x < t.z && t.x < box.z && box.y < t.w && t.y < box.w;
      });
      if (overlaps || taken.size() >= kMaxLabels) continue;
      taken.push_back(box);
      draw->AddText({box.x, box.y}, color, p.label.c_str());
    }
  }
  if (ImGui::IsItemHovered()) {
    const ImVec2 mouse = ImGui::GetIO().MousePos;
    for (const ScatterPoint& p : points) {
      const ImVec2 at = to_screen(p);
      if (std::abs(at.x - mouse.x) < 5.0f && std::abs(at.y - mouse.y) < 5.0f) {
        if (axis.percent) {
          ImGui::SetTooltip("%s (%s)\n%.4g ms, %.4g%% differing", p.label.c_str(), p.scene.c_str(),
                            p.time_ms, p.error_fraction * 100.0);
        } else {
          ImGui::SetTooltip("%s (%s)\n%.4g ms, %s %.4g", p.label.c_str(), p.scene.c_str(),
                            p.time_ms, axis.caption.c_str(), p.error_fraction);
        }
        break;
      }
    }
  }
}

}  // namespace cgw::gui
