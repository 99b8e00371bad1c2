// Perfect splits for primary rays (KdClipper, accel/kdtree.h). The rays of raycast-kdtree run
// through pixel centres only, so for them the part of a polygon inside a kd-tree cell is the
// set of pixel centres of the cell that the polygon covers (the one sampling rule, in its span
// form covered_spans()) at window depths inside the cell. A polygon's bounds in a cell are the
// box of those samples: x and y on pixel centres, z the depth plane's range over them.
//
// A cell that a polygon's box overlaps but none of its samples lie in does not get it, and a
// polygon that covers no pixel centre is in no leaf: no ray of the image can meet it there,
// so no answer changes, only the references.
#pragma once

#include <cstdint>
#include <vector>

#include "accel/kdtree.h"
#include "pipeline/screen_scene.h"

namespace cgw {

class SampleClipper final : public KdClipper {
 public:
  explicit SampleClipper(const ScreenScene& scene);

  // The bounds of polygon `prim`'s samples inside `cell`; empty when it has none there.
  Aabb clip(std::uint32_t prim, const Aabb& bounds, const Aabb& cell) const override;
  // The bounds of all of the polygon's samples in the image; empty when it covers none.
  Aabb samples_bounds(std::uint32_t prim) const;

 private:
  const ScreenScene& scene_;
  std::vector<double> depth_pad_;  // per polygon: window-depth rounding, plus a margin
};

}  // namespace cgw
