#include "raster/edge_stepper.h"

#include <algorithm>
#include <cassert>
#include <utility>

#include "raster/integer_math.h"

namespace cgw {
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
  // The edges' rows and their order first, in locals, then each slot written once: sorting the
  // slots in place read back what had just been stored, in other widths, and a profile put most
  // of this function's samples on those loads.
  int begin[kMaxEdges], end[kMaxEdges];
  const RasterEdge* source[kMaxEdges];
  std::size_t used = 0;
  for (std::size_t k = 0; k < count; ++k) {
    const RowRange rows = rows_spanned(edges[k], height);
    const int first = std::max(rows.begin, first_row);
    if (first >= rows.end) continue;
    begin[used] = first, end[used] = rows.end, source[used] = edges + k, ++used;
  }
  std::size_t order[kMaxEdges] = {0, 1, 2};
  if (used == 3) {  // the edge that starts last into slot 2
    const std::size_t last = begin[0] > begin[1] ? 0 : 1;
    if (begin[last] > begin[2]) std::swap(order[last], order[2]);
  }
  const auto b = [&](std::size_t slot) { return begin[order[slot]]; };
  const auto e = [&](std::size_t slot) { return end[order[slot]]; };
  // The paired shapes: two edges over the same rows (a triangle with a horizontal edge), or two
  // from the top row and a third from where the first of them ends to where the other ends.
  paired_ = false;
  if (used == 2 && b(0) == b(1) && e(0) == e(1)) {
    paired_ = true, top_ = b(0), bottom_ = e(0), switch_row_ = -1;
  } else if (used == 3 && b(0) == b(1) && e(0) != e(1) && b(2) == std::min(e(0), e(1)) &&
             e(2) == std::max(e(0), e(1))) {
    paired_ = true, top_ = b(0), bottom_ = e(2), switch_row_ = b(2);
  }
  for (std::size_t slot = 0; slot < kMaxEdges; ++slot) {
    Active& a = edges_[slot];
    if (slot < used) {
      a.rows.begin = b(slot), a.rows.end = e(slot);
      a.crossing = EdgeCrossing::at_row(*source[order[slot]], b(slot));
    } else {
      a.rows.begin = a.rows.end = 0;  // never active
    }
  }
}

}  // namespace cgw
