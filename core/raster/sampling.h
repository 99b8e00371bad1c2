// The one sampling rule every visibility algorithm shares.
//
//  1. Window coordinates: x to the right, y DOWN (row 0 is the top row of the image), in pixels.
//  2. Vertices are snapped to a fixed-point grid of 1/kSubpixelSteps pixel, so every edge test
//     below is exact integer arithmetic: two polygons sharing an edge compute bit-identical
//     answers for it, and a pixel on the edge goes to exactly one of them.
//  3. One sample per pixel, at the pixel centre (i + 0.5, j + 0.5).
//  4. Fill rule: top-left. An edge covers the scanlines y in [y_top, y_bottom) (half-open), and a
//     sample exactly on an edge belongs to the polygon whose interior lies to its right. For a
//     convex polygon that is Direct3D/OpenGL's top-left rule; for concave polygons it is the same
//     rule applied to even-odd crossing counting.
//  5. Depth is compared at the pixel centre; ties go to the lower polygon id (depth_wins()).
#pragma once

#include <cstdint>
#include <vector>

#include "raster/integer_math.h"
#include "scene/scene.h"

namespace cgw {

inline constexpr int kSubpixelBits = 8;
inline constexpr std::int64_t kSubpixelSteps = std::int64_t{1} << kSubpixelBits;

// A window-space point on the fixed-point grid.
struct FixedPoint {
  std::int64_t x = 0;
  std::int64_t y = 0;
  friend bool operator==(const FixedPoint&, const FixedPoint&) = default;
};

FixedPoint snap_to_grid(double x, double y);
inline double to_pixels(std::int64_t fixed) { return static_cast<double>(fixed) / kSubpixelSteps; }

// The fixed-point y of the sample row j (the centre of pixel row j).
inline std::int64_t sample_row_y(int j) { return j * kSubpixelSteps + kSubpixelSteps / 2; }

// One non-horizontal edge, stored top (smaller y) first, so both polygons sharing it see the
// same numbers whatever their winding.
struct RasterEdge {
  FixedPoint top;
  FixedPoint bottom;
  bool spans_row(std::int64_t row_y) const { return top.y <= row_y && row_y < bottom.y; }
  // Index of the first pixel whose centre is at or right of where the edge crosses the row:
  // samples i < first_pixel_right_of() lie left of the edge. Exact. Requires spans_row().
  std::int64_t first_pixel_right_of(std::int64_t row_y) const;
  // The same decision for one sample, without the division: is the centre of pixel i left of
  // where the edge crosses the row? Equal to i < first_pixel_right_of(row_y).
  bool sample_left_of_crossing(std::int64_t row_y, int i) const {
    const std::int64_t dy = bottom.y - top.y;
    const std::int64_t sample_x = i * kSubpixelSteps + kSubpixelSteps / 2;
    return (sample_x - top.x) * dy < (row_y - top.y) * (bottom.x - top.x);
  }
  // The crossing's x in pixels (for display and sorting; not used for coverage decisions).
  double crossing_x(std::int64_t row_y) const;
};

// Builds the edges of a closed polygon (horizontal edges carry no crossings and are left out).
std::vector<RasterEdge> make_raster_edges(const std::vector<FixedPoint>& polygon);

// Does the sample at the centre of pixel (i, j) lie inside the polygon? The point-wise form of
// the rule; covered_spans() is the span-wise form and the two agree exactly.
bool covers_sample(const std::vector<RasterEdge>& edges, int i, int j);

// A run of covered pixels [begin, end) on one row.
struct PixelSpan {
  int begin = 0;
  int end = 0;
  bool empty() const { return begin >= end; }
};

// The even-odd rule for one pair of sorted crossings (the 1st and 2nd, 3rd and 4th, ...): the
// samples [first, second) are inside; clipped to [0, width) and appended when not empty. Every
// span-wise form of the rule (covered_spans, the span walker, the scanline tables) pairs through
// this one function (even_odd_span is the same for one pair, returned; empty when clipped away).
inline PixelSpan even_odd_span(std::int64_t first, std::int64_t second, int width) {
  const std::int64_t begin = first > 0 ? first : 0;
  const std::int64_t end = second < width ? second : width;
  return begin < end ? PixelSpan{static_cast<int>(begin), static_cast<int>(end)} : PixelSpan{};
}
inline void append_even_odd_span(std::int64_t first, std::int64_t second, int width,
                                 std::vector<PixelSpan>& spans) {
  const PixelSpan span = even_odd_span(first, second, width);
  if (span.begin < span.end) spans.push_back(span);
}

// Appends to `spans` the covered runs of row j, clipped to [0, width), left to right.
// `scratch` avoids an allocation per row.
void covered_spans(const std::vector<RasterEdge>& edges, int j, int width,
                   std::vector<PixelSpan>& spans, std::vector<std::int64_t>& scratch);

// The deterministic depth test: does a sample at depth `z` from polygon `id` beat the stored
// (stored_z, stored_id)? Nearer wins (smaller z); an exact tie goes to the lower id.
// Bitwise, not short-circuit: no branch, so a vectorised caller (the z-buffer's span test)
// turns it into compares and selects.
template <typename Depth>
inline bool depth_wins(Depth z, PolygonId id, Depth stored_z, PolygonId stored_id) {
  return (z < stored_z) | ((z == stored_z) & (id < stored_id));
}

// Inline: every edge of every polygon the z-buffer walks starts here.
inline std::int64_t RasterEdge::first_pixel_right_of(std::int64_t row_y) const {
  // The edge crosses the row at x_c = top.x + (row_y - top.y) * dx / dy (fixed point).
  // Sample i is at or right of it when (i * S + S/2) * dy >= top.x * dy + (row_y - top.y) * dx.
  const std::int64_t dy = bottom.y - top.y;
  const std::int64_t dx = bottom.x - top.x;
  const std::int64_t crossing_times_dy = top.x * dy + (row_y - top.y) * dx;
  return ceil_div(crossing_times_dy - (kSubpixelSteps / 2) * dy, kSubpixelSteps * dy);
}

}  // namespace cgw
