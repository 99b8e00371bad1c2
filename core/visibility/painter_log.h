// The painter's algorithm as a painter would use it for transparency: every sample write in the
// order it paints them, far to near (splits and all), instead of only the last id at each sample.
// Painting with blending in this order composites each pixel's surfaces back to front.
#pragma once

#include <cstdint>
#include <vector>

#include "pipeline/screen_scene.h"
#include "visibility/frame.h"

namespace cgw {

struct PaintWrite {
  std::uint32_t pixel = 0;  // row-major index
  PolygonId id = kBackgroundId;
};

struct PaintLog {
  VisibilityFrame frame;           // what the painter leaves: raycast's ids
  std::vector<PaintWrite> writes;  // every write, in painting order
};

// The painter with its defaults (cycles split). AlgorithmError when its split limit is reached.
PaintLog paint_with_log(const ScreenScene& scene);

}  // namespace cgw
