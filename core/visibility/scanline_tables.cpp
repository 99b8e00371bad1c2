#include "visibility/scanline_tables.h"

#include <algorithm>
#include <cassert>
#include <cmath>
#include <limits>

#include "raster/integer_math.h"

namespace cgw {
namespace {

// Depth evaluations round a handful of times: the anchor (two products, two sums), each step
// (one sum), and the direct evaluation every other algorithm makes. The bound counts every
// rounding of an operand as large as the plane's largest term, and doubles it for safety.
constexpr double kRoundingsPerEvaluation = 4.0;
constexpr double kSafetyFactor = 2.0;
// Window depths lie in [0, 1], and the plane's coefficients come from subtracting terms of that
// size (depth_plane_from_eye_plane(): z0 = s0 / (n.z (far - near)) - near / (far - near)), so
// a plane whose coefficients are all tiny still carries rounding of that size.
constexpr double kDepthRangeSize = 1.0;

}  // namespace

template <typename Record>
ScanlineBuckets<Record>::ScanlineBuckets(std::vector<Record> records, int height)
    : records_(std::move(records)), offsets_(static_cast<std::size_t>(height) + 1, 0) {
  // By first row, stably, so within a bucket records keep their scene order.
  std::stable_sort(records_.begin(), records_.end(),
                   [](const Record& a, const Record& b) { return a.rows.begin < b.rows.begin; });
  for (const Record& r : records_) ++offsets_[static_cast<std::size_t>(r.rows.begin) + 1];
  for (std::size_t j = 1; j < offsets_.size(); ++j) offsets_[j] += offsets_[j - 1];
}

template class ScanlineBuckets<EdgeRecord>;
template class ScanlineBuckets<PolygonRecord>;

namespace {

std::vector<EdgeRecord> classify_edges(const ScreenScene& scene) {
  std::vector<EdgeRecord> records;
  for (std::size_t p = 0; p < scene.polygons.size(); ++p) {
    const std::vector<RasterEdge>& edges = scene.polygons[p].edges;
    for (std::size_t e = 0; e < edges.size(); ++e) {
      // Horizontal edges are not among RasterEdges at all; an edge between two sample rows
      // would never be active, so neither enters the table.
      const RowRange rows = rows_spanned(edges[e], scene.height());
      if (rows.empty()) continue;
      records.push_back({static_cast<std::uint32_t>(p), static_cast<std::uint32_t>(e), rows,
                         EdgeCrossing::at_row(edges[e], rows.begin)});
    }
  }
  return records;
}

std::vector<PolygonRecord> classify_polygons(const ScreenScene& scene,
                                             const EdgeClassificationTable& edges) {
  constexpr int kNoRow = std::numeric_limits<int>::max();
  std::vector<RowRange> rows(scene.polygons.size(), RowRange{kNoRow, 0});
  for (const EdgeRecord& e : edges.all()) {
    rows[e.polygon].begin = std::min(rows[e.polygon].begin, e.rows.begin);
    rows[e.polygon].end = std::max(rows[e.polygon].end, e.rows.end);
  }
  // A closed outline crosses every sample row between its top and bottom, so the rows with an
  // active edge are one run: [first edge row, last edge row].
  std::vector<PolygonRecord> records;
  for (std::size_t p = 0; p < rows.size(); ++p) {
    if (rows[p].begin == kNoRow) continue;
    records.push_back({static_cast<std::uint32_t>(p), scene.polygons[p].id, rows[p]});
  }
  return records;
}

}  // namespace

EdgeClassificationTable::EdgeClassificationTable(const ScreenScene& scene)
    : buckets_(classify_edges(scene), scene.height()) {}

PolygonClassificationTable::PolygonClassificationTable(const ScreenScene& scene,
                                                       const EdgeClassificationTable& edges)
    : buckets_(classify_polygons(scene, edges), scene.height()) {}

void ActivePolygonTable::update(int j, const PolygonClassificationTable& table) {
  std::erase_if(entries_, [j](const PolygonRecord& p) { return p.rows.end <= j; });
  const std::span<const PolygonRecord> starting = table.starting_at(j);
  entries_.insert(entries_.end(), starting.begin(), starting.end());
}

void ActiveEdgeTable::update(int j, const EdgeClassificationTable& table) {
  assert((row_ < 0 || j == row_ + 1) && "the active edge table steps one row at a time");
  std::erase_if(entries_, [j](const ActiveEdge& e) { return e.row_end <= j; });
  for (ActiveEdge& e : entries_) e.crossing.step_to_next_row();
  for (const EdgeRecord& r : table.starting_at(j)) {
    entries_.push_back({r.polygon, r.edge, r.rows.end, r.crossing});
  }
  row_ = j;
}

void ActiveEdgeTable::sort_by_crossing() {
  std::sort(entries_.begin(), entries_.end(), [](const ActiveEdge& a, const ActiveEdge& b) {
    return a.crossing.first_pixel() < b.crossing.first_pixel();
  });
}

void ActiveEdgeTable::sort_by_polygon_then_crossing() {
  std::sort(entries_.begin(), entries_.end(), [](const ActiveEdge& a, const ActiveEdge& b) {
    if (a.polygon != b.polygon) return a.polygon < b.polygon;
    return a.crossing.first_pixel() < b.crossing.first_pixel();
  });
}

void pair_crossings(std::span<const ActiveEdge> polygon_edges, int width,
                    std::vector<PixelSpan>& spans) {
  for (std::size_t k = 0; k + 1 < polygon_edges.size(); k += 2) {
    append_even_odd_span(polygon_edges[k].crossing.first_pixel(),
                         polygon_edges[k + 1].crossing.first_pixel(), width, spans);
  }
}

double depth_error_bound(const DepthPlane& plane, int width, int height) {
  const double largest_term = std::abs(plane.dzdx) * (width + 1.0) +
                              std::abs(plane.dzdy) * (height + 1.0) + std::abs(plane.z0) +
                              kDepthRangeSize;
  return kSafetyFactor * std::numeric_limits<double>::epsilon() *
         (width + kRoundingsPerEvaluation) * largest_term;
}

void record_scanline_step(const ScreenScene& scene, const ScanlineTables& tables, int j,
                          Trace& trace) {
  const std::int64_t row_y = sample_row_y(j);
  const std::span<const ActiveEdge> edges = tables.active_edges.entries();
  const std::span<const PolygonRecord> polygons = tables.active_polygons.entries();
  nlohmann::ordered_json edge_list = nlohmann::ordered_json::array();
  for (std::size_t k = 0; k < std::min(edges.size(), kTraceListCap); ++k) {
    const ScreenPolygon& poly = scene.polygons[edges[k].polygon];
    edge_list.push_back({{"id", poly.id},
                         {"x", poly.edges[edges[k].edge].crossing_x(row_y)},
                         {"first_pixel", edges[k].crossing.first_pixel()}});
  }
  nlohmann::ordered_json polygon_list = nlohmann::ordered_json::array();
  for (std::size_t k = 0; k < std::min(polygons.size(), kTraceListCap); ++k) {
    polygon_list.push_back(polygons[k].id);
  }
  trace.record({{"step", "scanline"},
                {"y", j},
                {"active_edges", std::move(edge_list)},
                {"active_polygons", std::move(polygon_list)},
                {"active_edge_count", edges.size()},
                {"active_polygon_count", polygons.size()}});
}

}  // namespace cgw
