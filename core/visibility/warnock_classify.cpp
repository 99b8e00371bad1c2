#include "visibility/warnock_classify.h"

#include <algorithm>
#include <array>
#include <limits>

#include "raster/integer_math.h"

namespace cgw::warnock {
namespace {

// The fixed-point coordinate of the sample of pixel column (or row) i.
std::int64_t sample_coordinate(int i) { return i * kSubpixelSteps + kSubpixelSteps / 2; }

// The closed rectangle spanned by a window's samples, on the fixed-point grid.
struct SampleRect {
  std::int64_t x0, y0, x1, y1;
};

SampleRect sample_rect(const Window& w) {
  return {sample_coordinate(w.x0), sample_coordinate(w.y0), sample_coordinate(w.x1 - 1),
          sample_coordinate(w.y1 - 1)};
}

// Sign of the cross product (b - a) x (p - a): which side of the line through a, b p lies on.
// Coordinates are window pixels times kSubpixelSteps (< 2^22 for an 8192 image), so the
// products stay far inside int64.
int side(const FixedPoint& a, const FixedPoint& b, std::int64_t px, std::int64_t py) {
  const std::int64_t c = (b.x - a.x) * (py - a.y) - (b.y - a.y) * (px - a.x);
  return (c > 0) - (c < 0);
}

// Does the closed segment a-b meet the closed rectangle r? Separating-axis test: two convex sets
// are disjoint exactly when the axes of the rectangle (x, y) or the segment's normal separate
// them strictly. Touching counts as meeting, so a sample on the boundary is never "inside".
bool segment_meets(const FixedPoint& a, const FixedPoint& b, const SampleRect& r) {
  if (std::max(a.x, b.x) < r.x0 || std::min(a.x, b.x) > r.x1) return false;
  if (std::max(a.y, b.y) < r.y0 || std::min(a.y, b.y) > r.y1) return false;
  const std::array<int, 4> s{side(a, b, r.x0, r.y0), side(a, b, r.x1, r.y0), side(a, b, r.x0, r.y1),
                             side(a, b, r.x1, r.y1)};
  const bool all_left = std::all_of(s.begin(), s.end(), [](int v) { return v > 0; });
  const bool all_right = std::all_of(s.begin(), s.end(), [](int v) { return v < 0; });
  return !all_left && !all_right;
}

bool boundary_meets(const ScreenPolygon& polygon, const SampleRect& r) {
  const std::vector<FixedPoint>& v = polygon.fixed;
  for (std::size_t k = 0; k < v.size(); ++k) {
    if (segment_meets(v[k], v[(k + 1) % v.size()], r)) return true;
  }
  return false;
}

}  // namespace

std::string_view to_string(Relation relation) {
  switch (relation) {
    case Relation::disjoint:
      return "disjoint";
    case Relation::contained:
      return "contained";
    case Relation::intersecting:
      return "intersecting";
    case Relation::surrounding:
      return "surrounding";
  }
  return "?";
}

SampleBounds sample_bounds(const ScreenPolygon& polygon, int width, int height) {
  std::int64_t x_lo = std::numeric_limits<std::int64_t>::max(), y_lo = x_lo;
  std::int64_t x_hi = std::numeric_limits<std::int64_t>::min(), y_hi = x_hi;
  for (const FixedPoint& p : polygon.fixed) {
    x_lo = std::min(x_lo, p.x), x_hi = std::max(x_hi, p.x);
    y_lo = std::min(y_lo, p.y), y_hi = std::max(y_hi, p.y);
  }
  // Sample i lies in [lo, hi] when lo <= i S + S/2 <= hi.
  const std::int64_t half = kSubpixelSteps / 2;
  const auto first = [&](std::int64_t lo, int size) {
    return static_cast<int>(std::clamp<std::int64_t>(ceil_div(lo - half, kSubpixelSteps), 0, size));
  };
  const auto end = [&](std::int64_t hi, int size) {
    return static_cast<int>(
        std::clamp<std::int64_t>(floor_div(hi - half, kSubpixelSteps) + 1, 0, size));
  };
  if (polygon.fixed.empty()) return {};
  return {first(x_lo, width), end(x_hi, width), first(y_lo, height), end(y_hi, height)};
}

Relation classify(const ScreenPolygon& polygon, const SampleBounds& b, const Window& w) {
  if (b.col_end <= w.x0 || b.col_begin >= w.x1 || b.row_end <= w.y0 || b.row_begin >= w.y1 ||
      b.col_begin >= b.col_end || b.row_begin >= b.row_end) {
    return Relation::disjoint;
  }
  if (!boundary_meets(polygon, sample_rect(w))) {
    // No sample of the window is on the boundary, so covers_sample() gives every one of them
    // the parity of its region: the one the top-left sample shows.
    return covers_sample(polygon.edges, w.x0, w.y0) ? Relation::surrounding : Relation::disjoint;
  }
  if (b.col_begin >= w.x0 && b.col_end <= w.x1 && b.row_begin >= w.y0 && b.row_end <= w.y1) {
    return Relation::contained;
  }
  return Relation::intersecting;
}

}  // namespace cgw::warnock
