// What a visibility algorithm answers: which polygon is seen at each pixel centre, at what
// depth, and how much work it took (counters and a per-pixel depth-complexity image).
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "measure/counters.h"
#include "scene/scene.h"

namespace cgw {

// A per-pixel counter an algorithm keeps beside depth complexity (kd-tree nodes visited...),
// for heat maps. Named like its counter without the family prefix.
struct PixelCounterImage {
  std::string name;
  std::vector<std::uint32_t> values;  // row-major, like ids
};

struct VisibilityFrame {
  int width = 0;
  int height = 0;
  std::vector<PolygonId> ids;  // row-major, row 0 at the top; 0 = background
  std::vector<float> depth;    // window depth of the visible sample; 1 = background
  std::vector<std::uint32_t> depth_complexity;  // polygons whose area contains the sample
  CounterSet counters;
  std::vector<PixelCounterImage> pixel_counters;  // optional, algorithm-specific

  VisibilityFrame() = default;
  VisibilityFrame(int w, int h)
      : width(w),
        height(h),
        ids(pixel_count(), kBackgroundId),
        depth(pixel_count(), 1.0f),
        depth_complexity(pixel_count(), 0) {}
  std::size_t pixel_count() const {
    return static_cast<std::size_t>(width) * static_cast<std::size_t>(height);
  }
  std::size_t index(int i, int j) const {
    return static_cast<std::size_t>(j) * static_cast<std::size_t>(width) +
           static_cast<std::size_t>(i);
  }
};

}  // namespace cgw
