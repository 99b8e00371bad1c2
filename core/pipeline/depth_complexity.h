// Depth complexity: how many polygons of a screen scene contain each pixel centre, under the
// shared sampling rule (raster/sampling.h). It is what VisibilityFrame::depth_complexity means for
// every algorithm. Algorithms that visit every (pixel, polygon) pair count it as they go; an
// algorithm that stops at the nearest polygon (ray casting through a kd-tree) does not meet the
// others, so run_visibility() counts it here for it, outside the algorithm's timed run.
#pragma once

#include <cstdint>
#include <vector>

#include "pipeline/screen_scene.h"

namespace cgw {

// Row-major, row 0 at the top, like VisibilityFrame::ids: one count per pixel.
std::vector<std::uint32_t> count_depth_complexity(const ScreenScene& scene);

// The same for one pixel (i, j): the polygons whose area contains its centre.
std::uint32_t polygons_containing_sample(const ScreenScene& scene, int i, int j);

}  // namespace cgw
