#include "visibility/trace_steps.h"

#include <algorithm>
#include <cstdio>
#include <map>

namespace cgw {
namespace {

// Steps of one list printed in full; longer lists end in "...".
constexpr std::size_t kListedItems = 6;
constexpr std::size_t kListedEdges = 4;

std::string number(const TraceEvent& value) {
  if (value.is_number_integer() || value.is_number_unsigned()) return value.dump();
  if (value.is_number_float()) {
    char text[32];
    std::snprintf(text, sizeof text, "%.4g", value.get<double>());
    return text;
  }
  return value.is_string() ? value.get<std::string>() : value.dump();
}

std::string field(const TraceEvent& e, const char* key) {
  return e.contains(key) ? number(e[key]) : std::string("?");
}

// "3", or "3 piece 1" for a piece of a split polygon.
std::string piece(const TraceEvent& e, const char* id_key, const char* piece_key) {
  const std::string id = field(e, id_key);
  const int number_of_piece = e.value(piece_key, 0);
  return number_of_piece == 0 ? id : id + " piece " + std::to_string(number_of_piece);
}

std::string id_list(const TraceEvent& ids) {
  if (!ids.is_array()) return "?";
  std::string out;
  for (std::size_t k = 0; k < ids.size() && k < kListedItems; ++k)
    out += (k > 0 ? ", " : "") + number(ids[k]);
  if (ids.size() > kListedItems) out += ", ...";
  return out;
}

std::string polygon_or_background(const TraceEvent& e, const char* key) {
  const std::string id = field(e, key);
  return id == "0" ? "the background" : "polygon " + id;
}

// --- painter (painter.cpp: compare, swap, cycle, split, draw, order) ---

std::string settled_text(const std::string& settled) {
  if (settled == "extents")
    return "P may go first by test (a): their screen extents do not overlap";
  if (settled == "p_behind_q_plane")
    return "P may go first by test (b): P lies wholly behind Q's plane";
  if (settled == "q_in_front_of_p_plane")
    return "P may go first by test (c): Q lies wholly in front of P's plane";
  if (settled == "projection")
    return "P may go first by test (d): where their projections overlap, P is behind Q";
  if (settled == "failed") return "all four tests failed: P is in front of Q somewhere";
  return "settled by '" + settled + "'";
}

std::string painter_compare(const TraceEvent& e) {
  return "painter: compare P=" + piece(e, "p", "p_piece") + " Q=" + piece(e, "q", "q_piece") +
         ": " + settled_text(e.value("settled_by", std::string()));
}

std::string painter_swap(const TraceEvent& e) {
  return "painter: swap P=" + field(e, "p") + " Q=" + field(e, "q") +
         " (test (d) failed: P is in front of Q somewhere); Q moves to the head of the list "
         "and is the new P";
}

std::string painter_cycle(const TraceEvent& e) {
  return "painter: cycle: P=" + field(e, "p") + " fails against Q=" + field(e, "q") +
         ", which was moved ahead already (chain " + id_list(e.value("ids", TraceEvent())) +
         "): no order of the whole polygons is right";
}

std::string painter_split(const TraceEvent& e) {
  std::string by;
  const TraceEvent cut = e.value("by", TraceEvent());
  if (cut.is_string()) {
    by = "in half on screen, at " + cut.get<std::string>() + " " + field(e, "at");
  } else {
    by = "by the plane of polygon " + number(cut);
  }
  const TraceEvent into = e.value("into", TraceEvent());
  const std::string pieces = into.is_array() && into.size() == 2
                                 ? "pieces " + number(into[0]) + " and " + number(into[1])
                                 : "two pieces";
  return "painter: split " + piece(e, "p", "piece") + " " + by + " into " + pieces +
         ", both put back in its place in the list";
}

std::string painter_draw(const TraceEvent& e) {
  return "painter: draw " + piece(e, "id", "piece") +
         ": its samples painted over whatever is there (no depth test)";
}

std::string painter_order(const TraceEvent& e) {
  return "painter: done; drawing order " + id_list(e.value("ids", TraceEvent()));
}

// --- Warnock (warnock.cpp: window) ---

std::string rule_text(const TraceEvent& e) {
  const std::string rule = e.value("rule", std::string());
  if (rule == "empty") return "empty: no polygon left, background";
  if (rule == "single") return "one polygon, " + field(e, "id") + ": painted where it covers";
  if (rule == "surrounder")
    return "polygon " + field(e, "id") + " surrounds it and is in front everywhere: painted whole";
  if (rule == "pixel")
    return "one pixel: the nearest at its centre, " + polygon_or_background(e, "id");
  if (rule == "depth_limit") return "at the depth limit: decided pixel by pixel";
  if (rule == "subdivide") return "not simple enough: split into quadrants";
  return "rule '" + rule + "'";
}

std::string warnock_window(const TraceEvent& e) {
  std::string relations;
  const TraceEvent polygons = e.value("polygons", TraceEvent());
  if (polygons.is_array()) {
    for (std::size_t k = 0; k < polygons.size() && k < kListedItems; ++k) {
      relations += (k > 0 ? ", " : "") + field(polygons[k], "id") + ": " +
                   polygons[k].value("class", std::string("?"));
    }
    if (e.value("relevant", std::size_t{0}) > std::min(polygons.size(), kListedItems))
      relations += ", ...";
  }
  return "warnock: window [" + field(e, "x0") + ", " + field(e, "x1") + ") x [" + field(e, "y0") +
         ", " + field(e, "y1") + "), level " + field(e, "level") + ", " + field(e, "relevant") +
         " relevant" + (relations.empty() ? "" : " (" + relations + ")") + ": " + rule_text(e);
}

// --- z-buffer (zbuffer.cpp: fragment) ---

std::string zbuffer_fragment(const TraceEvent& e) {
  return "z-buffer: fragment of polygon " + field(e, "id") + " at (" + field(e, "x") + ", " +
         field(e, "y") + "), depth " + field(e, "z") + ": " +
         (e.value("written", false) ? "nearer than the stored depth, written"
                                    : "not nearer than the stored depth, discarded");
}

// --- ray casting (raycast.cpp, raycast_kdtree.cpp: ray) ---

std::string raycast_ray(const TraceEvent& e) {
  return "ray casting: the ray through pixel (" + field(e, "x") + ", " + field(e, "y") +
         ") meets " + field(e, "hits") + " polygon(s); nearest: " + polygon_or_background(e, "id");
}

std::string kdtree_ray(const TraceEvent& e) {
  return "kd-tree: the ray through pixel (" + field(e, "x") + ", " + field(e, "y") + ") visits " +
         field(e, "nodes") + " nodes and tests " + field(e, "tested") +
         " polygon(s); nearest: " + polygon_or_background(e, "id");
}

// --- scanline algorithms (scanline_tables.cpp: scanline; scanline.cpp: interval) ---

std::string scanline_row(const TraceEvent& e) {
  std::string edges;
  const TraceEvent list = e.value("active_edges", TraceEvent());
  if (list.is_array()) {
    for (std::size_t k = 0; k < list.size() && k < kListedEdges; ++k) {
      edges += (k > 0 ? ", " : "") + field(list[k], "id") + " at x=" + field(list[k], "x");
    }
    if (list.size() > kListedEdges) edges += ", ...";
  }
  return "scanline y=" + field(e, "y") + ": " + field(e, "active_edge_count") + " active edge(s)" +
         (edges.empty() ? "" : " (" + edges + ")") + ", " + field(e, "active_polygon_count") +
         " active polygon(s) " + id_list(e.value("active_polygons", TraceEvent()));
}

std::string scanline_interval(const TraceEvent& e) {
  return "scanline y=" + field(e, "y") + ": interval [" + field(e, "x0") + ", " + field(e, "x1") +
         ") covered by " + id_list(e.value("covering", TraceEvent())) + ": " +
         polygon_or_background(e, "visible") + " is in front" +
         (e.value("split", false) ? " (a part of an interval split where polygons penetrate)" : "");
}

const std::map<std::string_view, std::vector<TraceStepDescriber>>& tables() {
  static const std::map<std::string_view, std::vector<TraceStepDescriber>> t{
      {"raycast", {{"ray", raycast_ray}}},
      {"raycast-kdtree", {{"ray", kdtree_ray}}},
      {"zbuffer", {{"fragment", zbuffer_fragment}}},
      {"scanline-zbuffer", {{"scanline", scanline_row}}},
      {"scanline", {{"scanline", scanline_row}, {"interval", scanline_interval}}},
      {"painter",
       {{"compare", painter_compare},
        {"swap", painter_swap},
        {"cycle", painter_cycle},
        {"split", painter_split},
        {"draw", painter_draw},
        {"order", painter_order}}},
      {"warnock", {{"window", warnock_window}}},
  };
  return t;
}

}  // namespace

const std::vector<TraceStepDescriber>* trace_step_describers(std::string_view algorithm) {
  const auto it = tables().find(algorithm);
  return it == tables().end() ? nullptr : &it->second;
}

std::string describe_trace_step(std::string_view algorithm, const TraceEvent& event) {
  const std::string step = event.value("step", std::string());
  if (const auto* table = trace_step_describers(algorithm)) {
    for (const TraceStepDescriber& d : *table) {
      if (d.step == step) return d.describe(event);
    }
  }
  return std::string(algorithm) + ": step '" + step + "' (no description): " + event.dump();
}

}  // namespace cgw
