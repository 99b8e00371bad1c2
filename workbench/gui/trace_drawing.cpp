// Replaying a visibility trace over the pane's image. What each algorithm records is listed in
// core/visibility/*.cpp next to its trace_->record() calls, and in words in
// visibility/trace_steps.h; here each algorithm has a table, step name -> drawer, and each kind
// of step is drawn the way the course draws it: painter's list with the pair being compared and
// the pieces a split makes, Warnock's windows coloured by the rule that decided them, the
// active edges of one scanline, z-buffer fragments and rays in order.
#include <algorithm>
#include <map>
#include <utility>

#include "gui/pane_output.h"

namespace cgw::gui {
namespace {

using Event = nlohmann::ordered_json;
using Points = std::vector<glm::dvec2>;
// Shapes drawn per pane and frame: enough to read, few enough for ImGui's 16-bit index buffers.
constexpr std::size_t kMaxShapes = 1500;
constexpr ImU32 kCurrent = IM_COL32(255, 230, 0, 255);
constexpr ImU32 kOther = IM_COL32(0, 230, 255, 255);
constexpr ImU32 kCut = IM_COL32(255, 60, 220, 255);
constexpr ImU32 kFirstPiece = IM_COL32(255, 150, 40, 230);
constexpr ImU32 kSecondPiece = IM_COL32(150, 255, 120, 230);
constexpr ImU32 kDrawn = IM_COL32(255, 255, 255, 160);
constexpr ImU32 kDim = IM_COL32(0, 0, 0, 140);
constexpr ImU32 kLabel = IM_COL32(255, 255, 255, 255);
constexpr float kCurrentThickness = 3.0f;
constexpr float kCutThickness = 3.0f;
// Not yet decided in a replay that builds the image: grey stripes of this period (pixels).
constexpr int kHatchPeriod = 6;
constexpr Rgb8 kHatchDark{34, 34, 40};
constexpr Rgb8 kHatchLight{58, 58, 66};

std::string kind_of(const Event& e) { return e.value("step", std::string()); }

ImU32 rule_color(const std::string& rule) {
  if (rule == "empty") return IM_COL32(150, 150, 150, 200);
  if (rule == "single") return IM_COL32(60, 220, 60, 230);
  if (rule == "surrounder") return IM_COL32(70, 130, 255, 230);
  if (rule == "pixel") return IM_COL32(255, 220, 0, 230);
  if (rule == "depth_limit") return IM_COL32(255, 60, 60, 255);
  return IM_COL32(255, 255, 255, 90);  // subdivided: its children say more
}

Points points_of(const Event& list) {
  Points out;
  if (!list.is_array()) return out;
  for (const Event& p : list) {
    if (p.is_array() && p.size() == 2 && p[0].is_number() && p[1].is_number())
      out.emplace_back(p[0].get<double>(), p[1].get<double>());
  }
  return out;
}

glm::dvec2 centre_of(const Points& points) {
  glm::dvec2 c(0.0);
  for (const glm::dvec2& p : points) c += p;
  return points.empty() ? c : c / static_cast<double>(points.size());
}

class TraceDrawer {
 public:
  TraceDrawer(const PaneOutput& out, TraceDrawing& drawing)
      : out_(out), events_(out.trace->events()), d_(drawing) {}

  // --- painter ---

  // The list's drawn pieces numbered in drawing order, then the current step's pieces.
  void painter_list(std::size_t step) const {
    dim();
    int order = 0;
    std::vector<std::size_t> draws;
    for (std::size_t k = 0; k <= step; ++k) {
      if (kind_of(events_[k]) == "draw") draws.push_back(k);
    }
    const std::size_t first = draws.size() > kMaxShapes / 2 ? draws.size() - kMaxShapes / 2 : 0;
    order = static_cast<int>(first);
    for (std::size_t n = first; n < draws.size(); ++n) {
      const Event& e = events_[draws[n]];
      const Points outline = piece_outline(e.value("id", 0u), e.value("piece", 0), draws[n]);
      add_outline(outline, kDrawn, 1.0f, false);
      add_label(centre_of(outline), std::to_string(++order), false);
    }
  }

  // compare: P yellow, Q cyan, each the piece compared.
  void painter_compare(std::size_t step) const {
    painter_list(step);
    const Event& e = events_[step];
    pair(e.value("p", 0u), e.value("p_piece", 0), e.value("q", 0u), e.value("q_piece", 0), step);
  }

  // swap and cycle name the polygons; the compare just before them names the pieces.
  void painter_pair(std::size_t step) const {
    painter_list(step);
    const Event& e = events_[step];
    const PolygonId p = e.value("p", 0u), q = e.value("q", 0u);
    int p_piece = 0, q_piece = 0;
    for (std::size_t k = step; k-- > 0;) {
      const Event& c = events_[k];
      if (kind_of(c) != "compare") continue;
      if (c.value("p", 0u) == p && c.value("q", 0u) == q) {
        p_piece = c.value("p_piece", 0);
        q_piece = c.value("q_piece", 0);
      }
      break;
    }
    pair(p, p_piece, q, q_piece, step);
  }

  // split: the piece split (yellow), the polygon whose plane cuts it (cyan), the two new pieces
  // and the splitting line: where Q's plane cuts P, seen on screen.
  void painter_split(std::size_t step) const {
    painter_list(step);
    const Event& e = events_[step];
    const PolygonId p = e.value("p", 0u);
    add_outline(piece_outline(p, e.value("piece", 0), step), kCurrent, kCurrentThickness, true);
    const Event by = e.value("by", Event());
    if (by.is_number()) add_outline(polygon_outline(by.get<PolygonId>()), kOther, 2.0f, true);
    const Event outlines = e.value("outlines", Event());
    if (outlines.is_array() && outlines.size() == 2) {
      add_outline(points_of(outlines[0]), kFirstPiece, 1.5f, true);
      add_outline(points_of(outlines[1]), kSecondPiece, 1.5f, true);
    }
    const Points line = points_of(e.value("line", Event()));
    if (line.size() == 2) {
      add(TraceShape::Kind::line, line, kCut, kCutThickness, true);
      add_label(line[1], by.is_number() ? "plane of " + std::to_string(by.get<PolygonId>()) : "cut",
                true);
    }
  }

  // draw: the piece drawn, with its own outline (a piece of a split is not its whole polygon).
  void painter_draw(std::size_t step) const {
    painter_list(step);
    const Event& e = events_[step];
    add_outline(piece_outline(e.value("id", 0u), e.value("piece", 0), step), kCurrent,
                kCurrentThickness, true);
  }

  void painter_order(std::size_t step) const { painter_list(step); }

  // --- Warnock ---

  // The windows decided so far outlined in the colour of their rule (the image under them is
  // built window by window: image_at_step()), the current window filled.
  void windows(std::size_t step) const {
    std::size_t drawn = 0;
    for (std::size_t k = step + 1; k-- > 0 && drawn < kMaxShapes;) {
      const Event& e = events_[k];
      if (kind_of(e) != "window") continue;
      const Points box{{e.value("x0", 0), e.value("y0", 0)}, {e.value("x1", 0), e.value("y1", 0)}};
      const ImU32 color = rule_color(e.value("rule", std::string()));
      if (k == step) {
        add(TraceShape::Kind::filled_rect, box, (color & 0x00FFFFFFu) | 0x50000000u, 1.0f, true);
        add(TraceShape::Kind::rect, box, kCurrent, kCurrentThickness, true);
      } else {
        add(TraceShape::Kind::rect, box, color, 1.0f, false);
      }
      ++drawn;
    }
  }

  // --- z-buffer fragments (green: written, red: lost the depth test) and rays ---

  void pixels(std::size_t step) const {
    std::size_t drawn = 0;
    for (std::size_t k = step + 1; k-- > 0 && drawn < kMaxShapes; ++drawn) {
      const Event& e = events_[k];
      const bool written = e.value("written", true);
      const double x = e.value("x", 0), y = e.value("y", 0);
      add(TraceShape::Kind::filled_rect, {{x, y}, {x + 1, y + 1}},
          written ? IM_COL32(40, 255, 40, 200) : IM_COL32(255, 40, 40, 220), 1.0f, k == step);
    }
    const Event& e = events_[step];
    const double x = e.value("x", 0), y = e.value("y", 0);
    add(TraceShape::Kind::rect, {{x - 1, y - 1}, {x + 2, y + 2}}, kCurrent, 2.0f, true);
  }

  // --- scanlines: the line, its active edges at their crossings, the spans found on it ---

  void scanline(std::size_t step) const {
    const Event& current = events_[step];
    const int y = current.value("y", 0);
    add(TraceShape::Kind::line, {{0.0, y + 0.5}, {double(out_.width), y + 0.5}}, kCurrent, 1.0f,
        true);
    // The scanline event of this row lists the active edges, whichever step is current.
    std::size_t row_step = step;
    while (row_step > 0 &&
           !(kind_of(events_[row_step]) == "scanline" && events_[row_step].value("y", -1) == y)) {
      --row_step;
    }
    const Event& line = events_[row_step];
    if (kind_of(line) == "scanline" && line.contains("active_edges")) {
      for (const Event& edge : line["active_edges"]) {
        const double x = edge.value("x", 0.0);
        add(TraceShape::Kind::line, {{x, y - 2.5}, {x, y + 3.5}},
            polygon_color(edge.value("id", 0u)), 3.0f, true);
      }
    }
    for (std::size_t k = row_step; k <= step; ++k) {
      const Event& e = events_[k];
      if (kind_of(e) != "interval" || e.value("y", -1) != y) continue;
      const double x0 = e.value("x0", 0), x1 = e.value("x1", 0);
      add(TraceShape::Kind::filled_rect, {{x0, y + 2.0}, {x1, y + 4.0}},
          polygon_color(e.value("visible", 0u)), 1.0f, k == step);
      if (k == step) {
        add(TraceShape::Kind::rect, {{x0, y + 1.5}, {x1, y + 4.5}}, kCurrent, 1.0f, true);
      }
    }
  }

 private:
  void dim() const {
    add(TraceShape::Kind::filled_rect, {{0.0, 0.0}, {double(out_.width), double(out_.height)}},
        kDim, 1.0f, false);
  }

  void add(TraceShape::Kind kind, Points points, ImU32 color, float thickness, bool current) const {
    TraceShape shape;
    shape.kind = kind;
    shape.points = std::move(points);
    shape.color = color;
    shape.thickness = thickness;
    shape.current = current;
    d_.shapes.push_back(std::move(shape));
  }

  void add_outline(Points points, ImU32 color, float thickness, bool current) const {
    if (points.size() < 2) return;
    add(TraceShape::Kind::outline, std::move(points), color, thickness, current);
  }

  void add_label(const glm::dvec2& at, std::string text, bool current) const {
    add(TraceShape::Kind::label, {at}, kLabel, 1.0f, current);
    d_.shapes.back().text = std::move(text);
  }

  void pair(PolygonId p, int p_piece, PolygonId q, int q_piece, std::size_t step) const {
    add_outline(piece_outline(p, p_piece, step), kCurrent, kCurrentThickness, true);
    add_outline(piece_outline(q, q_piece, step), kOther, kCurrentThickness, true);
  }

  Points polygon_outline(PolygonId id) const {
    const auto& polygons = out_.screen->polygons;
    const auto it = std::lower_bound(polygons.begin(), polygons.end(), id,
                                     [](const ScreenPolygon& p, PolygonId v) { return p.id < v; });
    Points points;
    if (it == polygons.end() || it->id != id) return points;
    for (const glm::dvec3& v : it->window) points.emplace_back(v.x, v.y);
    return points;
  }

  // Piece 0 is the whole polygon; a piece of a split has the outline its split recorded (piece
  // numbers are never reused within a polygon, so one split made it).
  Points piece_outline(PolygonId id, int piece, std::size_t before) const {
    if (piece == 0) return polygon_outline(id);
    if (!splits_indexed_) {
      for (std::size_t k = 0; k < events_.size(); ++k) {
        const Event& e = events_[k];
        if (kind_of(e) != "split") continue;
        const Event into = e.value("into", Event());
        for (std::size_t n = 0; into.is_array() && n < into.size(); ++n) {
          if (into[n].is_number()) split_of_[{e.value("p", 0u), into[n].get<int>()}] = {k, n};
        }
      }
      splits_indexed_ = true;
    }
    const auto it = split_of_.find({id, piece});
    if (it != split_of_.end() && it->second.first <= before) {
      const Event outlines = events_[it->second.first].value("outlines", Event());
      if (outlines.is_array() && it->second.second < outlines.size())
        return points_of(outlines[it->second.second]);
    }
    return polygon_outline(id);  // a trace without the pieces' outlines
  }

  ImU32 polygon_color(PolygonId id) const {
    if (id == kBackgroundId || id > out_.polygon_colors.size()) return IM_COL32(255, 255, 255, 255);
    const Rgb8 c = out_.polygon_colors[id - 1];
    return IM_COL32(c.r, c.g, c.b, 255);
  }

  const PaneOutput& out_;
  const std::vector<Event>& events_;
  TraceDrawing& d_;
  // (polygon, piece) -> (the split that made it, which of its two pieces), found once.
  mutable std::map<std::pair<PolygonId, int>, std::pair<std::size_t, std::size_t>> split_of_;
  mutable bool splits_indexed_ = false;
};

using StepDrawer = void (TraceDrawer::*)(std::size_t) const;

struct AlgorithmDrawers {
  std::vector<std::pair<std::string_view, StepDrawer>> steps;
  bool builds_image_by_windows = false;  // Warnock: each window decides its pixels once
};

// Per algorithm, its step names (as visibility/trace_steps.h describes them) -> drawer.
const std::map<std::string_view, AlgorithmDrawers>& drawer_tables() {
  static const std::map<std::string_view, AlgorithmDrawers> tables{
      {"raycast", {{{"ray", &TraceDrawer::pixels}}}},
      {"raycast-kdtree", {{{"ray", &TraceDrawer::pixels}}}},
      {"zbuffer", {{{"fragment", &TraceDrawer::pixels}}}},
      {"scanline-zbuffer", {{{"scanline", &TraceDrawer::scanline}}}},
      {"scanline", {{{"scanline", &TraceDrawer::scanline}, {"interval", &TraceDrawer::scanline}}}},
      {"painter",
       {{{"compare", &TraceDrawer::painter_compare},
         {"swap", &TraceDrawer::painter_pair},
         {"cycle", &TraceDrawer::painter_pair},
         {"split", &TraceDrawer::painter_split},
         {"draw", &TraceDrawer::painter_draw},
         {"order", &TraceDrawer::painter_order}}}},
      {"warnock", {{{"window", &TraceDrawer::windows}}, true}},
  };
  return tables;
}

StepDrawer find_drawer(std::string_view algorithm, std::string_view step) {
  const auto it = drawer_tables().find(algorithm);
  if (it == drawer_tables().end()) return nullptr;
  for (const auto& [name, drawer] : it->second.steps) {
    if (name == step) return drawer;
  }
  return nullptr;
}

}  // namespace

bool has_step_drawer(std::string_view algorithm, std::string_view step) {
  return find_drawer(algorithm, step) != nullptr;
}

TraceDrawing trace_drawing(const PaneOutput& out, std::size_t step) {
  TraceDrawing drawing;
  if (!out.trace || out.trace->events().empty() || !out.screen) return drawing;
  step = std::min(step, out.trace->events().size() - 1);
  const std::string& algorithm = out.recipe.visibility.name;
  const std::string kind = kind_of(out.trace->events()[step]);
  const StepDrawer drawer = find_drawer(algorithm, kind);
  if (drawer == nullptr) {
    drawing.note = "no drawing for " + algorithm + "'s step '" + kind + "' (its record is below)";
    return drawing;
  }
  const TraceDrawer d(out, drawing);
  (d.*drawer)(step);
  return drawing;
}

void draw_trace(const PaneOutput& out, const ImageCanvas& canvas, std::size_t step) {
  const TraceDrawing drawing = trace_drawing(out, step);
  ImDrawList* draw = canvas.draw;
  const auto at = [&](const glm::dvec2& p) { return canvas.at(p.x, p.y); };
  std::vector<ImVec2> points;
  for (const TraceShape& s : drawing.shapes) {
    switch (s.kind) {
      case TraceShape::Kind::outline:
        points.clear();
        for (const glm::dvec2& p : s.points) points.push_back(at(p));
        draw->AddPolyline(points.data(), static_cast<int>(points.size()), s.color,
                          ImDrawFlags_Closed, s.thickness);
        break;
      case TraceShape::Kind::line:
        if (s.points.size() == 2)
          draw->AddLine(at(s.points[0]), at(s.points[1]), s.color, s.thickness);
        break;
      case TraceShape::Kind::rect:
        if (s.points.size() == 2)
          draw->AddRect(at(s.points[0]), at(s.points[1]), s.color, 0.0f, 0, s.thickness);
        break;
      case TraceShape::Kind::filled_rect:
        if (s.points.size() == 2) draw->AddRectFilled(at(s.points[0]), at(s.points[1]), s.color);
        break;
      case TraceShape::Kind::label:
        if (!s.points.empty()) {
          const ImVec2 p = at(s.points[0]);
          draw->AddText({p.x + 1.0f, p.y + 1.0f}, IM_COL32(0, 0, 0, 255), s.text.c_str());
          draw->AddText(p, s.color, s.text.c_str());
        }
        break;
    }
  }
  if (!drawing.note.empty()) {
    // Said on the image, on a dark band, so a step without a drawing is seen, not passed over.
    const ImVec2 size = ImGui::CalcTextSize(drawing.note.c_str());
    const ImVec2 a = canvas.origin;
    draw->AddRectFilled(a, {a.x + size.x + 8.0f, a.y + size.y + 6.0f}, IM_COL32(120, 0, 0, 220));
    draw->AddText({a.x + 4.0f, a.y + 3.0f}, kLabel, drawing.note.c_str());
  }
}

std::vector<std::uint32_t> pixel_decision_steps(const PaneOutput& out) {
  const auto it = drawer_tables().find(out.recipe.visibility.name);
  if (!out.trace || it == drawer_tables().end() || !it->second.builds_image_by_windows) return {};
  const int w = out.width, h = out.height;
  std::vector<std::uint32_t> decided(std::size_t(std::max(w, 0)) * std::size_t(std::max(h, 0)),
                                     kNotDecided);
  const auto& events = out.trace->events();
  for (std::size_t k = 0; k < events.size(); ++k) {
    const Event& e = events[k];
    if (kind_of(e) != "window" || e.value("rule", std::string()) == "subdivide") continue;
    for (int y = std::max(e.value("y0", 0), 0); y < std::min(e.value("y1", 0), h); ++y) {
      for (int x = std::max(e.value("x0", 0), 0); x < std::min(e.value("x1", 0), w); ++x) {
        std::uint32_t& d = decided[std::size_t(y) * std::size_t(w) + std::size_t(x)];
        d = std::min(d, static_cast<std::uint32_t>(k));
      }
    }
  }
  return decided;
}

Image8 image_at_step(const Image8& view, const std::vector<std::uint32_t>& decided,
                     std::size_t step) {
  if (decided.size() != view.pixels.size()) return view;
  Image8 image = view;
  for (int y = 0; y < image.height; ++y) {
    for (int x = 0; x < image.width; ++x) {
      const std::size_t k = std::size_t(y) * std::size_t(image.width) + std::size_t(x);
      if (decided[k] != kNotDecided && decided[k] <= step) continue;
      image.pixels[k] = (x + y) % kHatchPeriod < kHatchPeriod / 2 ? kHatchDark : kHatchLight;
    }
  }
  return image;
}

}  // namespace cgw::gui
