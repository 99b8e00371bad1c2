// Replaying a visibility trace over the pane's image. What each algorithm records is listed in
// core/visibility/*.cpp next to its trace_->record() calls; each kind of step is drawn the way
// the course draws it: painter's list with the pair being compared, Warnock's windows coloured
// by the rule that decided them, the active edges of one scanline, z-buffer fragments in order.
#include <algorithm>

#include "gui/pane_output.h"

namespace cgw::gui {
namespace {

using Event = nlohmann::ordered_json;
// Shapes drawn per pane and frame: enough to read, few enough for ImGui's 16-bit index buffers.
constexpr std::size_t kMaxShapes = 1500;
constexpr ImU32 kCurrent = IM_COL32(255, 230, 0, 255);
constexpr ImU32 kOther = IM_COL32(0, 230, 255, 255);
constexpr ImU32 kDim = IM_COL32(0, 0, 0, 140);

std::string kind_of(const Event& e) { return e.value("step", std::string()); }

ImU32 rule_color(const std::string& rule) {
  if (rule == "empty") return IM_COL32(150, 150, 150, 200);
  if (rule == "single") return IM_COL32(60, 220, 60, 230);
  if (rule == "surrounder") return IM_COL32(70, 130, 255, 230);
  if (rule == "pixel") return IM_COL32(255, 220, 0, 230);
  if (rule == "depth_limit") return IM_COL32(255, 60, 60, 255);
  return IM_COL32(255, 255, 255, 90);  // subdivided: its children say more
}

class TraceDrawer {
 public:
  TraceDrawer(const PaneOutput& out, const ImageCanvas& canvas) : out_(out), c_(canvas) {}

  void polygon_outline(PolygonId id, ImU32 color, float thickness) const {
    const auto& polygons = out_.screen->polygons;
    const auto it = std::lower_bound(polygons.begin(), polygons.end(), id,
                                     [](const ScreenPolygon& p, PolygonId v) { return p.id < v; });
    if (it == polygons.end() || it->id != id || it->window.size() < 2) return;
    std::vector<ImVec2> points;
    for (const glm::dvec3& v : it->window) points.push_back(c_.at(v.x, v.y));
    c_.draw->AddPolyline(points.data(), static_cast<int>(points.size()), color, ImDrawFlags_Closed,
                         thickness);
  }

  ImU32 polygon_color(PolygonId id) const {
    if (id == kBackgroundId || id > out_.polygon_colors.size()) return IM_COL32(255, 255, 255, 255);
    const Rgb8 c = out_.polygon_colors[id - 1];
    return IM_COL32(c.r, c.g, c.b, 255);
  }

  void pixel(int x, int y, ImU32 color) const {
    c_.draw->AddRectFilled(c_.at(x, y), c_.at(x + 1, y + 1), color);
  }

  // Painter: the list's drawn polygons numbered in order, the pair of the current step marked.
  void painter(std::size_t step) const {
    dim();
    const auto& events = out_.trace->events();
    int order = 0;
    for (std::size_t k = 0; k <= step; ++k) {
      if (kind_of(events[k]) != "draw") continue;
      const PolygonId id = events[k].value("id", 0u);
      polygon_outline(id, IM_COL32(255, 255, 255, 160), 1.0f);
      label_polygon(id, std::to_string(++order));
    }
    const Event& e = events[step];
    if (e.contains("id")) polygon_outline(e["id"].get<PolygonId>(), kCurrent, 3.0f);
    if (e.contains("p") && e["p"].is_number())
      polygon_outline(e["p"].get<PolygonId>(), kCurrent, 3.0f);
    if (e.contains("q") && e["q"].is_number())
      polygon_outline(e["q"].get<PolygonId>(), kOther, 3.0f);
  }

  // Warnock: every window decided so far, coloured by the rule that decided it.
  void windows(std::size_t step) const {
    const auto& events = out_.trace->events();
    std::size_t drawn = 0;
    for (std::size_t k = step + 1; k-- > 0 && drawn < kMaxShapes;) {
      const Event& e = events[k];
      if (kind_of(e) != "window") continue;
      const ImVec2 a = c_.at(e.value("x0", 0), e.value("y0", 0));
      const ImVec2 b = c_.at(e.value("x1", 0), e.value("y1", 0));
      const ImU32 color = rule_color(e.value("rule", std::string()));
      if (k == step) {
        c_.draw->AddRectFilled(a, b, (color & 0x00FFFFFFu) | 0x50000000u);
        c_.draw->AddRect(a, b, kCurrent, 0.0f, 0, 3.0f);
      } else {
        c_.draw->AddRect(a, b, color);
      }
      ++drawn;
    }
  }

  // z-buffer fragments (green: written, red: lost the depth test) or ray-casting rays.
  void pixels(std::size_t step) const {
    const auto& events = out_.trace->events();
    std::size_t drawn = 0;
    for (std::size_t k = step + 1; k-- > 0 && drawn < kMaxShapes; ++drawn) {
      const Event& e = events[k];
      const bool written = e.value("written", true);
      pixel(e.value("x", 0), e.value("y", 0),
            written ? IM_COL32(40, 255, 40, 200) : IM_COL32(255, 40, 40, 220));
    }
    const Event& e = events[step];
    const int x = e.value("x", 0), y = e.value("y", 0);
    c_.draw->AddRect(c_.at(x - 1, y - 1), c_.at(x + 2, y + 2), kCurrent, 0.0f, 0, 2.0f);
  }

  // Scanlines: the line, its active edges at their crossings, and the spans found on it so far.
  void scanline(std::size_t step) const {
    const auto& events = out_.trace->events();
    const Event& current = events[step];
    const int y = current.value("y", 0);
    const float line_y = c_.at(0, y + 0.5).y;
    c_.draw->AddLine({c_.origin.x, line_y}, {c_.at(out_.width, 0).x, line_y}, kCurrent, 1.0f);
    // The scanline event of this row lists the active edges, whichever step is current.
    std::size_t row_step = step;
    while (row_step > 0 &&
           !(kind_of(events[row_step]) == "scanline" && events[row_step].value("y", -1) == y)) {
      --row_step;
    }
    const Event& line = events[row_step];
    if (kind_of(line) == "scanline" && line.contains("active_edges")) {
      for (const Event& edge : line["active_edges"]) {
        const PolygonId id = edge.value("id", 0u);
        const ImVec2 at = c_.at(edge.value("x", 0.0), y + 0.5);
        c_.draw->AddLine({at.x, at.y - 6.0f}, {at.x, at.y + 6.0f}, polygon_color(id), 3.0f);
        c_.draw->AddCircle(at, 4.0f, kCurrent);
      }
    }
    for (std::size_t k = row_step; k <= step; ++k) {
      const Event& e = events[k];
      if (kind_of(e) != "interval" || e.value("y", -1) != y) continue;
      const ImVec2 a = c_.at(e.value("x0", 0), y + 0.5), b = c_.at(e.value("x1", 0), y + 0.5);
      c_.draw->AddLine({a.x, a.y + 8.0f}, {b.x, b.y + 8.0f}, polygon_color(e.value("visible", 0u)),
                       4.0f);
      if (k == step) c_.draw->AddRect({a.x, a.y + 5.0f}, {b.x, b.y + 11.0f}, kCurrent);
    }
  }

 private:
  void dim() const { c_.draw->AddRectFilled(c_.origin, c_.at(out_.width, out_.height), kDim); }

  void label_polygon(PolygonId id, const std::string& text) const {
    const auto& polygons = out_.screen->polygons;
    const auto it = std::lower_bound(polygons.begin(), polygons.end(), id,
                                     [](const ScreenPolygon& p, PolygonId v) { return p.id < v; });
    if (it == polygons.end() || it->id != id || it->window.empty()) return;
    glm::dvec3 centre(0.0);
    for (const glm::dvec3& v : it->window) centre += v;
    centre /= static_cast<double>(it->window.size());
    c_.draw->AddText(c_.at(centre.x, centre.y), IM_COL32(255, 255, 255, 255), text.c_str());
  }

  const PaneOutput& out_;
  const ImageCanvas& c_;
};

}  // namespace

void draw_trace(const PaneOutput& out, const ImageCanvas& canvas, std::size_t step) {
  if (!out.trace || out.trace->events().empty() || !out.screen) return;
  step = std::min(step, out.trace->events().size() - 1);
  const TraceDrawer drawer(out, canvas);
  const std::string kind = kind_of(out.trace->events()[step]);
  if (kind == "window") {
    drawer.windows(step);
  } else if (kind == "fragment" || kind == "ray") {
    drawer.pixels(step);
  } else if (kind == "scanline" || kind == "interval") {
    drawer.scanline(step);
  } else {
    drawer.painter(step);
  }
}

}  // namespace cgw::gui
