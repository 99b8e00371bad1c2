#include "raster/edge_stepper.h"

#include <algorithm>
#include <cassert>
#include <utility>

#include "raster/integer_math.h"

namespace cgw {
EdgeCrossing EdgeCrossing::at_row(const RasterEdge& edge, int j) {
  const std::int64_t row_y = sample_row_y(j);
  const std::int64_t dy = edge.bottom.y - edge.top.y;
  const std::int64_t dx = edge.bottom.x - edge.top.x;
  assert(dy > 0 && "horizontal edges have no crossings");
  EdgeCrossing c;
  c.denominator_ = kSubpixelSteps * dy;
  // The same numerator as RasterEdge::first_pixel_right_of(), whose answer is ceil(N / D).
  const std::int64_t numerator =
      edge.top.x * dy + (row_y - edge.top.y) * dx - (kSubpixelSteps / 2) * dy;
  c.first_pixel_ = edge.first_pixel_right_of(row_y);
  c.remainder_ = c.first_pixel_ * c.denominator_ - numerator;
  const std::int64_t numerator_step = kSubpixelSteps * dx;
  c.step_whole_ = floor_div(numerator_step, c.denominator_);
  c.step_remainder_ = numerator_step - c.step_whole_ * c.denominator_;
  return c;
}

void PolygonSpanWalker::reset(const std::vector<RasterEdge>& edges, int first_row, int height) {
  edges_.clear();
  for (const RasterEdge& e : edges) {
    RowRange rows = rows_spanned(e, height);
    rows.begin = std::max(rows.begin, first_row);
    if (rows.empty()) continue;
    edges_.push_back({rows, EdgeCrossing::at_row(e, rows.begin)});
  }
}

void PolygonSpanWalker::next_row(int j, int width, std::vector<PixelSpan>& spans) {
  crossings_.clear();
  for (Active& a : edges_) {
    if (j < a.rows.begin || j >= a.rows.end) continue;
    crossings_.push_back(a.crossing.first_pixel());
    a.crossing.step_to_next_row();
  }
  if (crossings_.size() == 2) {  // a convex polygon's row: no sort needed
    if (crossings_[1] < crossings_[0]) std::swap(crossings_[0], crossings_[1]);
  } else {
    std::sort(crossings_.begin(), crossings_.end());
  }
  for (std::size_t k = 0; k + 1 < crossings_.size(); k += 2) {
    append_even_odd_span(crossings_[k], crossings_[k + 1], width, spans);
  }
}

void SmallPolygonSpanWalker::reset(const RasterEdge* edges, std::size_t count, int first_row,
                                   int height) {
  assert(count <= kMaxEdges);
  std::size_t used = 0;
  for (std::size_t k = 0; k < count; ++k) {
    RowRange rows = rows_spanned(edges[k], height);
    rows.begin = std::max(rows.begin, first_row);
    if (rows.empty()) continue;
    edges_[used++] = {rows, EdgeCrossing::at_row(edges[k], rows.begin)};
  }
  // The paired shapes: two edges over the same rows (a triangle with a horizontal edge), or two
  // from the top row and a third from where the first of them ends to where the other ends.
  if (used == 3) {  // the edge that starts last into slot 2
    const std::size_t last = edges_[0].rows.begin > edges_[1].rows.begin ? 0 : 1;
    if (edges_[last].rows.begin > edges_[2].rows.begin) std::swap(edges_[last], edges_[2]);
  }
  const RowRange* r[kMaxEdges] = {&edges_[0].rows, &edges_[1].rows, &edges_[2].rows};
  paired_ = false;
  if (used == 2 && r[0]->begin == r[1]->begin && r[0]->end == r[1]->end) {
    paired_ = true, top_ = r[0]->begin, bottom_ = r[0]->end, switch_row_ = -1;
  } else if (used == 3 && r[0]->begin == r[1]->begin && r[0]->end != r[1]->end &&
             r[2]->begin == std::min(r[0]->end, r[1]->end) && r[2]->end == std::max(r[0]->end, r[1]->end)) {
    paired_ = true, top_ = r[0]->begin, bottom_ = r[2]->end, switch_row_ = r[2]->begin;
  }
  for (; used < kMaxEdges; ++used) edges_[used].rows = {};  // never active
}

}  // namespace cgw
