// Error of a visibility result against the reference: the pixels whose id differs.
#pragma once

#include <cstdint>
#include <vector>

#include "visibility/frame.h"

namespace cgw {

struct IdDifference {
  std::uint64_t pixels_differing = 0;
  double fraction = 0.0;           // of all pixels
  std::vector<std::uint8_t> mask;  // 1 where the ids differ
};

// Frames must have the same size (std::invalid_argument otherwise).
IdDifference compare_ids(const VisibilityFrame& result, const VisibilityFrame& reference);

}  // namespace cgw
