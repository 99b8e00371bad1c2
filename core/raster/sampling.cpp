#include "raster/sampling.h"

#include <algorithm>
#include <cmath>

#include "raster/integer_math.h"

namespace cgw {

FixedPoint snap_to_grid(double x, double y) {
  const double s = static_cast<double>(kSubpixelSteps);
  return {static_cast<std::int64_t>(std::llround(x * s)),
          static_cast<std::int64_t>(std::llround(y * s))};
}

double RasterEdge::crossing_x(std::int64_t row_y) const {
  const double t = static_cast<double>(row_y - top.y) / static_cast<double>(bottom.y - top.y);
  return to_pixels(top.x) + t * to_pixels(bottom.x - top.x);
}

std::vector<RasterEdge> make_raster_edges(const std::vector<FixedPoint>& polygon) {
  std::vector<RasterEdge> edges;
  edges.reserve(polygon.size());
  for (std::size_t k = 0; k < polygon.size(); ++k) {
    const FixedPoint& a = polygon[k];
    const FixedPoint& b = polygon[(k + 1) % polygon.size()];
    if (a.y == b.y) continue;
    edges.push_back(a.y < b.y ? RasterEdge{a, b} : RasterEdge{b, a});
  }
  return edges;
}

bool covers_sample(const std::vector<RasterEdge>& edges, int i, int j) {
  const std::int64_t row_y = sample_row_y(j);
  bool inside = false;
  for (const RasterEdge& e : edges) {
    if (e.spans_row(row_y) && e.sample_left_of_crossing(row_y, i)) inside = !inside;
  }
  return inside;
}

void covered_spans(const std::vector<RasterEdge>& edges, int j, int width,
                   std::vector<PixelSpan>& spans, std::vector<std::int64_t>& scratch) {
  const std::int64_t row_y = sample_row_y(j);
  scratch.clear();
  for (const RasterEdge& e : edges) {
    if (e.spans_row(row_y)) scratch.push_back(e.first_pixel_right_of(row_y));
  }
  std::sort(scratch.begin(), scratch.end());
  // Even-odd: the samples between the 1st and 2nd crossing, 3rd and 4th, ... are inside.
  for (std::size_t k = 0; k + 1 < scratch.size(); k += 2) {
    append_even_odd_span(scratch[k], scratch[k + 1], width, spans);
  }
}

}  // namespace cgw
