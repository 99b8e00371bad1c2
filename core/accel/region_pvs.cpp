#include "accel/region_pvs.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <set>

#include "accel/aabb.h"

namespace cgw {
namespace {

using Point2 = glm::dvec2;  // floor plan: (x, z)

double cross(const Point2& a, const Point2& b) { return a.x * b.y - a.y * b.x; }

// A portal as crossed from one cell into the other: its floor-plan segment with the end on the
// left and the end on the right of the direction of travel.
struct CrossedPortal {
  Point2 left, right;
};

CrossedPortal crossed(const Portal& p, const Cell& from) {
  // The wall axis is the one the portal is flat in; travel runs along it, away from `from`.
  const bool wall_x = p.lo.x == p.hi.x;
  const Point2 a(p.lo.x, p.lo.z), b(p.hi.x, p.hi.z);
  const double at = wall_x ? p.lo.x : p.lo.z;
  const double from_centre = wall_x ? 0.5 * (from.lo.x + from.hi.x) : 0.5 * (from.lo.z + from.hi.z);
  const double sign = from_centre < at ? 1.0 : -1.0;
  const Point2 travel = wall_x ? Point2(sign, 0.0) : Point2(0.0, sign);
  const Point2 middle = 0.5 * (a + b);
  return cross(travel, a - middle) > 0.0 ? CrossedPortal{a, b} : CrossedPortal{b, a};
}

class Stabber {
 public:
  explicit Stabber(RegionPvsStats& stats) : stats_(stats) {}

  // Is there a line with every left end on its left (or on it) and every right end on its
  // right (or on it)? Touching counts: the set stays conservative.
  bool stabbable(const std::vector<CrossedPortal>& portals) {
    ++stats_.portal_sequences;
    if (portals.size() <= 1) return true;
    std::vector<Point2> points;
    double scale = 1.0;
    for (const CrossedPortal& p : portals) {
      points.push_back(p.left);
      points.push_back(p.right);
      scale = std::max({scale, std::abs(p.left.x), std::abs(p.left.y), std::abs(p.right.x),
                        std::abs(p.right.y)});
    }
    const double eps = 1e-12 * scale * scale;
    for (std::size_t i = 0; i < points.size(); ++i) {
      for (std::size_t j = 0; j < points.size(); ++j) {
        if (i == j || points[i] == points[j]) continue;
        ++stats_.stabbing_lines_tried;
        const Point2 o = points[i], d = points[j] - points[i];
        bool ok = true;
        for (const CrossedPortal& p : portals) {
          if (cross(d, p.left - o) < -eps || cross(d, p.right - o) > eps) {
            ok = false;
            break;
          }
        }
        if (ok) return true;
      }
    }
    return false;
  }

 private:
  RegionPvsStats& stats_;
};

struct CellGraph {
  const Scene& scene;
  std::vector<std::vector<std::size_t>> portals_of;  // per cell, indices into scene.portals

  explicit CellGraph(const Scene& s) : scene(s), portals_of(s.cells.size()) {
    for (std::size_t p = 0; p < s.portals.size(); ++p) {
      portals_of[s.portals[p].from].push_back(p);
      portals_of[s.portals[p].to].push_back(p);
    }
  }
  std::size_t other_side(std::size_t portal, std::size_t cell) const {
    const Portal& p = scene.portals[portal];
    return p.from == cell ? p.to : p.from;
  }
  void flood(std::size_t cell, std::set<std::size_t>& reached) const {
    if (!reached.insert(cell).second) return;
    for (std::size_t p : portals_of[cell]) flood(other_side(p, cell), reached);
  }
};

// Depth-first over portal sequences from one source cell, extending a sequence only while a
// line still stabs it all.
void follow(const CellGraph& graph, std::size_t cell, std::vector<CrossedPortal>& sequence,
            std::vector<bool>& on_path, std::set<std::size_t>& visible, Stabber& stabber,
            const RegionPvsOptions& options, RegionPvsStats& stats) {
  for (std::size_t p : graph.portals_of[cell]) {
    const std::size_t next = graph.other_side(p, cell);
    if (on_path[next]) continue;
    if (static_cast<int>(sequence.size()) >= options.max_portals) {
      ++stats.depth_limit_hits;
      graph.flood(next, visible);
      continue;
    }
    sequence.push_back(crossed(graph.scene.portals[p], graph.scene.cells[cell]));
    if (stabber.stabbable(sequence)) {
      visible.insert(next);
      on_path[next] = true;
      follow(graph, next, sequence, on_path, visible, stabber, options, stats);
      on_path[next] = false;
    }
    sequence.pop_back();
  }
}

}  // namespace

std::optional<std::size_t> cell_containing(const Scene& scene, const glm::dvec3& point) {
  for (std::size_t c = 0; c < scene.cells.size(); ++c) {
    if (Aabb{scene.cells[c].lo, scene.cells[c].hi}.contains(point)) return c;
  }
  return std::nullopt;
}

RegionPvsStats precompute_region_pvs(Scene& scene, const RegionPvsOptions& options) {
  const auto start = std::chrono::steady_clock::now();
  RegionPvsStats stats;
  if (scene.cells.empty()) return stats;
  const CellGraph graph(scene);
  Stabber stabber(stats);
  // Polygons by cell.
  std::vector<std::vector<PolygonId>> in_cell(scene.cells.size());
  std::vector<PolygonId> outside;
  for (const Polygon& poly : scene.polygons) {
    const Aabb box = bounds_of(poly.vertices);
    bool any = false;
    for (std::size_t c = 0; c < scene.cells.size(); ++c) {
      if (box.overlaps({scene.cells[c].lo, scene.cells[c].hi})) {
        in_cell[c].push_back(poly.id);
        any = true;
      }
    }
    if (!any) outside.push_back(poly.id);
  }
  stats.polygons_outside_cells = outside.size();
  for (std::size_t s = 0; s < scene.cells.size(); ++s) {
    std::set<std::size_t> visible = {s};
    std::vector<CrossedPortal> sequence;
    std::vector<bool> on_path(scene.cells.size(), false);
    on_path[s] = true;
    follow(graph, s, sequence, on_path, visible, stabber, options, stats);
    Cell& cell = scene.cells[s];
    cell.pvs_cells.assign(visible.begin(), visible.end());
    std::set<PolygonId> polygons(outside.begin(), outside.end());
    for (std::size_t c : visible) polygons.insert(in_cell[c].begin(), in_cell[c].end());
    cell.pvs_polygons.assign(polygons.begin(), polygons.end());
  }
  stats.build_ms =
      std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count();
  return stats;
}

}  // namespace cgw
