// Pictures of measurements: per-pixel counters as heat maps, and where two results differ.
#pragma once

#include <cstdint>
#include <vector>

#include "io/image.h"

namespace cgw {

// Colour for t in [0,1] on a perceptually ordered ramp (black, blue, cyan, green, yellow, red,
// white), so more work is brighter.
Rgb8 heat_color(double t);

// values == 0 maps to black; 1..max_value along the ramp. max_value 0 means "the largest value".
Image8 heat_map(const std::vector<std::uint32_t>& values, int width, int height,
                std::uint32_t max_value = 0);

// The reference image greyed and darkened, with the pixels where mask != 0 in bright magenta.
Image8 difference_image(const Image8& reference, const std::vector<std::uint8_t>& mask);

}  // namespace cgw
