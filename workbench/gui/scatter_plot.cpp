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

constexpr float kPad = 8.0f;         // between the frame and the plot's edges
constexpr double kMinTimeMs = 1e-4;  // log axis: times below this are drawn at it
constexpr std::size_t kMaxLabels = 24;
constexpr float kHoverReach = 12.0f;  // pixels from a point that still show its tooltip
constexpr double kMinDecades = 0.5;   // narrowest time axis
constexpr double kErrorPad = 0.1;     // of the error axis's span, beyond its extreme points
constexpr ImU32 kPaneColor = IM_COL32(255, 200, 40, 255);
constexpr ImU32 kBenchColor = IM_COL32(90, 160, 255, 220);
constexpr ImU32 kFrontColor = IM_COL32(255, 90, 90, 255);
constexpr ImU32 kAxisColor = IM_COL32(200, 200, 200, 255);

// The point whose label is under `mouse`, if any.
const ScatterPoint* labels_hovered(
    const std::vector<std::pair<ImVec4, const ScatterPoint*>>& labels, ImVec2 mouse) {
  for (const auto& [box, p] : labels) {
    if (mouse.x >= box.x && mouse.x < box.z && mouse.y >= box.y && mouse.y < box.w) return p;
  }
  return nullptr;
}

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
    ScatterPoint point{row.value("algorithm", std::string("?")),
                       row.value("scene", std::string("?")),
                       row["time_ms"].value("median", 0.0),
                       row["error"].value("fraction", 0.0),
                       true,
                       {}};
    if (row.contains("counters") && row["counters"].is_object()) {
      for (const auto& [name, value] : row["counters"].items()) {
        if (value.is_number()) point.counters.set(name, value.get<double>());
      }
    }
    points.push_back(std::move(point));
  }
  return points;
}

PaneErrors pane_errors(const std::vector<const PaneOutput*>& panes, ImageMeasure measure) {
  PaneErrors out;
  bool any = false, all_measured = true;
  for (const PaneOutput* p : panes) {
    if (p == nullptr || !p->failure.empty()) continue;
    any = true;
    all_measured = all_measured && p->counters.has(measure_counter(measure));
  }
  out.by_measure = any && all_measured;
  if (out.by_measure) {
    out.axis = {measure_caption(measure) + " against the reference" +
                    (higher_is_better(measure) ? ", higher is better (at the bottom)" : ""),
                false, higher_is_better(measure)};
  }
  for (const PaneOutput* p : panes) {
    if (p == nullptr || !p->failure.empty()) {
      out.values.push_back(std::nullopt);
    } else {
      out.values.push_back(out.by_measure ? p->counters.get(measure_counter(measure))
                                          : p->fraction_differing);
    }
  }
  return out;
}

std::vector<std::size_t> pareto_front(const std::vector<ScatterPoint>& points,
                                      bool higher_is_better) {
  const auto better = [&](double a, double b) { return higher_is_better ? a > b : a < b; };
  std::vector<std::size_t> order(points.size());
  std::iota(order.begin(), order.end(), 0);
  std::sort(order.begin(), order.end(), [&](std::size_t a, std::size_t b) {
    if (points[a].time_ms != points[b].time_ms) return points[a].time_ms < points[b].time_ms;
    return better(points[a].error, points[b].error);
  });
  std::vector<std::size_t> front;
  for (std::size_t k : order) {
    if (front.empty() || better(points[k].error, points[front.back()].error)) front.push_back(k);
  }
  return front;
}

void draw_scatter_plot(const std::vector<ScatterPoint>& points, ImVec2 size,
                       const ErrorAxis& axis) {
  ImGui::InvisibleButton("scatter", size);
  const bool hovered = ImGui::IsItemHovered();  // before anything else becomes the last item
  ImDrawList* draw = ImGui::GetWindowDrawList();
  const ImVec2 p0 = ImGui::GetItemRectMin(), p1 = ImGui::GetItemRectMax();
  // Room for the axis labels, in the font's size: the error's caption above the frame, its
  // scale left of it (as wide as its labels, below), the time's ticks and caption under it.
  const float line = ImGui::GetTextLineHeight();
  ImVec2 a{p0.x + kPad, p0.y + line + kPad};
  const ImVec2 b{p1.x - kPad, p1.y - 2.0f * line - 10.0f};
  if (points.empty()) {
    draw->AddRect(a, b, kAxisColor);
    draw->AddText({a.x + 8.0f, a.y + 8.0f}, kAxisColor, "no results yet");
    return;
  }
  double t_lo = 1e300, t_hi = -1e300, e_lo = 1e300, e_hi = -1e300;
  for (const ScatterPoint& p : points) {
    const double t = std::log10(std::max(p.time_ms, kMinTimeMs));
    t_lo = std::min(t_lo, t);
    t_hi = std::max(t_hi, t);
    if (std::isfinite(p.error)) e_lo = std::min(e_lo, p.error), e_hi = std::max(e_hi, p.error);
  }
  if (e_lo > e_hi) e_lo = e_hi = 0.0;  // no finite error (every PSNR infinite)
  // Padded so that no point sits on the frame; at least kMinDecades wide.
  const double pad = std::max((t_hi - t_lo) * 0.1, (kMinDecades - (t_hi - t_lo)) / 2.0);
  t_lo -= pad;
  t_hi += pad;
  // The better end at the bottom: 0 for an error, the highest value (padded) for PSNR and SSIM,
  // whose top is the lowest value (padded). An infinite PSNR (no error) lies on the bottom.
  double worst = 0.0, best = 0.0;
  if (axis.higher_is_better) {
    const double span = e_hi - e_lo;
    const double margin = span > 0.0 ? span * kErrorPad : std::abs(e_hi) * kErrorPad + 1e-3;
    worst = e_lo - margin;
    best = e_hi + margin;
  } else {
    worst = (e_hi > 0.0 ? e_hi : 0.01) * (1.0 + kErrorPad);
  }
  char worst_text[32], best_text[32];
  if (axis.percent) {
    std::snprintf(worst_text, sizeof worst_text, "%.2g%%", worst * 100.0);
    std::snprintf(best_text, sizeof best_text, "0%%");
  } else {
    std::snprintf(worst_text, sizeof worst_text, "%.3g", worst);
    std::snprintf(best_text, sizeof best_text, "%.3g", best);
  }
  a.x = p0.x + std::max(ImGui::CalcTextSize(worst_text).x, ImGui::CalcTextSize(best_text).x) + kPad;
  draw->AddRect(a, b, kAxisColor);
  const auto to_screen = [&](const ScatterPoint& p) {
    const double t = std::log10(std::max(p.time_ms, kMinTimeMs));
    const double e = std::isfinite(p.error) ? p.error : (p.error > 0 ? best : worst);
    const double u = (t - t_lo) / (t_hi - t_lo);
    const double v = std::clamp((e - best) / (worst - best), 0.0, 1.0);
    return ImVec2{a.x + static_cast<float>(u) * (b.x - a.x),
                  b.y - static_cast<float>(v) * (b.y - a.y)};
  };
  char text[64];
  // Labels drawn so far (x0, y0, x1, y1): a tick or point label that would overlap one is left
  // out (a point's is in its tooltip).
  std::vector<ImVec4> taken;
  const auto overlaps_taken = [&](const ImVec4& box) {
    return std::any_of(taken.begin(), taken.end(), [&](const ImVec4& t) {
      return box.x < t.z && t.x < box.z && box.y < t.w && t.y < box.w;
    });
  };
  // Ticks at 1, 2 and 5 times each power of ten inside the range.
  for (double decade = std::floor(t_lo); decade <= t_hi; decade += 1.0) {
    for (const double mantissa : {1.0, 2.0, 5.0}) {
      const double t = decade + std::log10(mantissa);
      if (t < t_lo || t > t_hi) continue;
      const float x = a.x + static_cast<float>((t - t_lo) / (t_hi - t_lo)) * (b.x - a.x);
      draw->AddLine({x, b.y}, {x, b.y + 4.0f}, kAxisColor);
      std::snprintf(text, sizeof text, "%g", std::pow(10.0, t));
      const float w = ImGui::CalcTextSize(text).x;
      const ImVec4 box{x - w / 2.0f - 2.0f, b.y + 6.0f, x + w / 2.0f + 2.0f, b.y + 6.0f + line};
      if (overlaps_taken(box)) continue;
      taken.push_back(box);
      draw->AddText({x - w / 2.0f, b.y + 6.0f}, kAxisColor, text);
    }
  }
  draw->AddText({p0.x + 2.0f, a.y}, kAxisColor, worst_text);
  draw->AddText({p0.x + 2.0f, b.y - line}, kAxisColor, best_text);
  // Each axis named where it cannot run into the other's labels or the points: the time under
  // its ticks, the error above the frame.
  draw->AddText({a.x + 4.0f, b.y + 8.0f + line}, kAxisColor, "time per frame (ms, log)");
  const std::string error_caption = "^ " + axis.caption;
  draw->PushClipRect(p0, {b.x, a.y}, true);
  draw->AddText({a.x, p0.y + 2.0f}, kAxisColor, error_caption.c_str());
  draw->PopClipRect();

  // One front for the panes and one for the bench rows: they are different experiments.
  for (const bool bench : {false, true}) {
    std::vector<ScatterPoint> subset;
    for (const ScatterPoint& p : points) {
      if (p.from_bench == bench) subset.push_back(p);
    }
    const std::vector<std::size_t> front = pareto_front(subset, axis.higher_is_better);
    for (std::size_t k = 1; k < front.size(); ++k) {
      draw->AddLine(to_screen(subset[front[k - 1]]), to_screen(subset[front[k]]), kFrontColor,
                    2.0f);
    }
  }
  // Panes first, so their labels win over the bench's; a label that would overlap one already
  // drawn is left to the tooltip.
  std::vector<std::pair<ImVec4, const ScatterPoint*>> labels;  // for hovering
  for (const bool bench : {false, true}) {
    for (const ScatterPoint& p : points) {
      if (p.from_bench != bench) continue;
      const ImVec2 at = to_screen(p);
      const ImU32 color = bench ? kBenchColor : kPaneColor;
      draw->AddCircleFilled(at, bench ? 3.0f : 5.0f, color);
      const ImVec2 text_size = ImGui::CalcTextSize(p.label.c_str());
      // Right of the point, or left of it where the frame would cut the label.
      const float left = at.x + 6.0f + text_size.x > b.x ? at.x - 6.0f - text_size.x : at.x + 6.0f;
      // Beside the point, inside the frame (a point on the bottom line has its label above it).
      const float top = std::clamp(at.y - text_size.y / 2.0f, a.y, b.y - text_size.y);
      const ImVec4 box{left, top, left + text_size.x, top + text_size.y};
      if (overlaps_taken(box) || taken.size() >= kMaxLabels) continue;
      taken.push_back(box);
      labels.emplace_back(box, &p);
      draw->AddText({box.x, box.y}, color, p.label.c_str());
    }
  }
  if (hovered) {
    // The point whose label is under the mouse, else the nearest within reach of a hand on a
    // mouse (a point is a few pixels; on a projector less than that).
    const ImVec2 mouse = ImGui::GetIO().MousePos;
    const ScatterPoint* shown = labels_hovered(labels, mouse);
    const bool on_label = shown != nullptr;
    float nearest = std::max(kHoverReach, ImGui::GetFontSize());
    for (std::size_t k = 0; !on_label && k < points.size(); ++k) {
      const ImVec2 at = to_screen(points[k]);
      const float d = std::hypot(at.x - mouse.x, at.y - mouse.y);
      if (d < nearest) nearest = d, shown = &points[k];
    }
    if (shown != nullptr) {
      const ScatterPoint& p = *shown;
      if (axis.percent) {
        ImGui::SetTooltip("%s (%s)\n%.4g ms, %.4g%% differing", p.label.c_str(), p.scene.c_str(),
                          p.time_ms, p.error * 100.0);
      } else {
        ImGui::SetTooltip("%s (%s)\n%.4g ms, %s %.4g", p.label.c_str(), p.scene.c_str(), p.time_ms,
                          axis.caption.c_str(), p.error);
      }
    }
  }
}

}  // namespace cgw::gui
