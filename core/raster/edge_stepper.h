// Stepping an edge's crossing from one sample row to the next, exactly: the incremental form of
// RasterEdge::first_pixel_right_of(). Scanline algorithms keep one per active edge; the z-buffer
// walks each polygon's rows with them (PolygonSpanWalker), so no row costs a division.
#pragma once

#include <algorithm>
#include <cassert>
#include <cstdint>
#include <vector>

#include "raster/integer_math.h"
#include "raster/sampling.h"

namespace cgw {

// The crossing of one edge with successive sample rows, stepped exactly (a DDA on the
// fixed-point grid, like Bresenham's). With dy = bottom.y - top.y, dx = bottom.x - top.x,
// D = S dy and N(j) = top.x dy + (sample_row_y(j) - top.y) dx - (S/2) dy (sampling.cpp), the
// crossing pixel is ceil(N / D). The state keeps it as an integer pixel plus a remainder:
//   first_pixel * D - N(j) == remainder,  0 <= remainder < D,
// and N grows by S dx = step_whole D + step_remainder per row, so a step is one add and one
// compare, never a division, and never a rounding.
class EdgeCrossing {
 public:
  EdgeCrossing() = default;
  // The state on row j (one exact division, as the notes' table stores x at the top).
  static EdgeCrossing at_row(const RasterEdge& edge, int j);
  void step_to_next_row();
  // step_to_next_row() where `mask` is all ones, nothing where it is zero.
  void step_to_next_row_if(std::int64_t mask);
  std::int64_t first_pixel() const { return first_pixel_; }
  std::int64_t remainder() const { return remainder_; }

 private:
  std::int64_t first_pixel_ = 0;
  std::int64_t remainder_ = 0;
  std::int64_t denominator_ = 1;
  std::int64_t step_whole_ = 0;
  std::int64_t step_remainder_ = 0;
};

// Sample rows [begin, end) of the image that an edge spans (sampling rule 4: y_top <= row_y <
// y_bottom). Empty for an edge that ends between two sample rows.
struct RowRange {
  int begin = 0;
  int end = 0;
  bool empty() const { return begin >= end; }
};
// Inline: every edge of every polygon the z-buffer walks is looked up here.
inline RowRange rows_spanned(const RasterEdge& edge, int height) {
  // The first sample row at or below a fixed-point y (sample rows are at j S + S/2).
  const auto first_row_at_or_below = [](std::int64_t y) {
    return static_cast<int>(ceil_div(y - kSubpixelSteps / 2, kSubpixelSteps));
  };
  const int begin = std::max(first_row_at_or_below(edge.top.y), 0);
  const int end = std::min(first_row_at_or_below(edge.bottom.y), height);
  return {begin, std::max(begin, end)};
}

// One polygon's covered spans, row after row from `first_row`, from exactly stepped crossings.
// Row for row it gives what covered_spans() gives (the same integers, paired the same way).
class PolygonSpanWalker {
 public:
  PolygonSpanWalker() = default;
  PolygonSpanWalker(const std::vector<RasterEdge>& edges, int first_row, int height) {
    reset(edges, first_row, height);
  }
  // Starts over on another polygon, reusing the storage (no allocation per polygon).
  void reset(const std::vector<RasterEdge>& edges, int first_row, int height);
  // Appends row j's spans, clipped to [0, width), then steps to row j + 1. Rows must be asked
  // for in order, starting at first_row.
  void next_row(int j, int width, std::vector<PixelSpan>& spans);

 private:
  struct Active {
    RowRange rows;
    EdgeCrossing crossing;
  };
  std::vector<Active> edges_;
  std::vector<std::int64_t> crossings_;
};

// The same walk for a polygon with at most three non-horizontal edges (every triangle): a
// closed polygon's row crosses an even number of them, so each row has no span or exactly one,
// between the two active crossings. No list, no sort: the z-buffer's walker for triangles.
// Row for row it gives what PolygonSpanWalker gives.
class SmallPolygonSpanWalker {
 public:
  static constexpr std::size_t kMaxEdges = 3;
  // Requires edges.size() <= kMaxEdges.
  void reset(const RasterEdge* edges, std::size_t count, int first_row, int height);
  // Row j's span clipped to [0, width) (empty when nothing is covered), then steps to row j + 1.
  // Rows must be asked for in order, starting at first_row.
  PixelSpan next_row(int j, int width);
  // Whether reset() found the paired shape (below): tests check that both walks are taken.
  bool paired() const { return paired_; }

 private:
  struct Active {
    RowRange rows;
    EdgeCrossing crossing;
  };
  // Paired: a triangle's usual shape, found by reset(). Every row of [top_, bottom_) crosses
  // edges_[0] and edges_[1] and no other row crosses any edge; edges_[2], if used, takes over
  // at switch_row_ from the one of them that ends there. Otherwise every slot is looked at on
  // every row (unused ones have no rows).
  Active edges_[kMaxEdges];
  bool paired_ = false;
  int top_ = 0, bottom_ = 0, switch_row_ = -1;
};

// Inline, so that a walker's reset writes the state straight into its slot instead of getting it
// back through the stack and copying it.
[[gnu::always_inline]] inline EdgeCrossing EdgeCrossing::at_row(const RasterEdge& edge, int j) {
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

// Inline: called once per active edge per row by every scanline algorithm.
[[gnu::always_inline]] inline void EdgeCrossing::step_to_next_row() {
  // N' = N + step_whole D + step_remainder, so with r'' = r - step_remainder in (-D, D):
  // first' D - r' = (first + step_whole) D - r'', and r' is brought back into [0, D).
  // Branch-free: whether r'' < 0 follows the edge's slope row by row, which a predictor misses
  // about half the time on the z-buffer's small triangles.
  step_to_next_row_if(-1);
}

[[gnu::always_inline]] inline void EdgeCrossing::step_to_next_row_if(std::int64_t mask) {
  first_pixel_ += step_whole_ & mask;
  remainder_ -= step_remainder_ & mask;
  const std::int64_t borrow = remainder_ >> 63;  // -1 where r'' < 0, else 0 (0 when not stepped)
  remainder_ += denominator_ & borrow;
  first_pixel_ -= borrow;
}

[[gnu::always_inline]] inline PixelSpan SmallPolygonSpanWalker::next_row(int j, int width) {
  if (paired_) {  // two crossings, always stepped: no test per edge
    if (j < top_ || j >= bottom_) return {};
    if (j == switch_row_) (edges_[0].rows.end == j ? edges_[0] : edges_[1]) = edges_[2];
    const std::int64_t c0 = edges_[0].crossing.first_pixel(), c1 = edges_[1].crossing.first_pixel();
    edges_[0].crossing.step_to_next_row();
    edges_[1].crossing.step_to_next_row();
    return c0 < c1 ? even_odd_span(c0, c1, width) : even_odd_span(c1, c0, width);
  }
  // Without a branch per edge: every slot is looked at (unused ones have no rows), the active
  // crossings packed to the front, the active edges stepped.
  std::int64_t crossing[kMaxEdges];
  std::size_t n = 0;
  for (Active& a : edges_) {
    const bool active = j >= a.rows.begin && j < a.rows.end;
    crossing[n] = a.crossing.first_pixel();
    n += active;
    a.crossing.step_to_next_row_if(-static_cast<std::int64_t>(active));
  }
  if (n != 2) return {};  // 0 on rows the polygon does not reach
  return crossing[0] < crossing[1] ? even_odd_span(crossing[0], crossing[1], width)
                                   : even_odd_span(crossing[1], crossing[0], width);
}

}  // namespace cgw
