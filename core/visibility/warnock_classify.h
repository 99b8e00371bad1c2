// Warnock's relation of a polygon to a window (the course's four: 分离 disjoint, 包含 contained,
// 相交 intersecting, 包围 surrounding), decided on the window's SAMPLES (pixel centres) under
// the shared sampling rule (raster/sampling.h), so that a "simple enough" decision never paints
// a sample that covers_sample() would not give the polygon. Every answer is exact or
// conservative in the safe direction ("intersecting"), which only makes the algorithm
// subdivide more. The depth side of "simple enough" is in warnock_depth.h.
#pragma once

#include <cstdint>
#include <string_view>

#include "pipeline/screen_scene.h"

namespace cgw::warnock {

// A rectangle of whole pixels [x0, x1) x [y0, y1); its samples are the centres of its pixels.
struct Window {
  int x0 = 0, y0 = 0, x1 = 0, y1 = 0;
  int width() const { return x1 - x0; }
  int height() const { return y1 - y0; }
  bool is_pixel() const { return width() == 1 && height() == 1; }
  std::uint64_t pixel_count() const {
    return static_cast<std::uint64_t>(width()) * static_cast<std::uint64_t>(height());
  }
};

// What a polygon is to a window, in terms of the window's samples:
//   disjoint     - it covers none of them;
//   contained    - every sample it covers anywhere in the image lies in the window;
//   surrounding  - it covers all of them;
//   intersecting - anything else (also the answer whenever the cheap tests cannot prove more).
enum class Relation { disjoint, contained, intersecting, surrounding };
std::string_view to_string(Relation relation);

// The pixels whose centres lie in the closed bounding box of a polygon's snapped vertices,
// clamped to the image: a tight superset of the samples it covers (ScreenPolygon's own bounds
// keep a pixel of slack). Computed once per polygon per run.
struct SampleBounds {
  int col_begin = 0, col_end = 0, row_begin = 0, row_end = 0;  // [begin, end)
};
SampleBounds sample_bounds(const ScreenPolygon& polygon, int width, int height);

// Exact or safely conservative, integer arithmetic on the fixed-point grid:
//  1. bounds miss the window                                   -> disjoint;
//  2. no boundary segment meets the closed rectangle spanned by the window's samples: the
//     rectangle lies in one region of the even-odd rule, so all its samples share the coverage
//     of its top-left sample                                   -> surrounding or disjoint;
//  3. bounds inside the window                                 -> contained;
//  4. otherwise                                                -> intersecting.
// Works for concave polygons too (step 2 does not need convexity).
Relation classify(const ScreenPolygon& polygon, const SampleBounds& bounds, const Window& window);

}  // namespace cgw::warnock
