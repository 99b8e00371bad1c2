// A pixel's ray tree drawn over the frame: each ray cast as a segment in window coordinates, from
// where it starts to what it hit (or `miss_length` along it when it hit nothing, or towards a
// directional light), cut where it passes in front of the near plane so that what lies behind
// the eye is not drawn. Rays the limits stopped are not segments.
#pragma once

#include <glm/glm.hpp>
#include <vector>

#include "pipeline/view_transform.h"
#include "raytrace/ray_tree.h"

namespace cgw {

struct WindowSegment {
  glm::dvec2 a{0.0}, b{0.0};  // window pixels (x right, y down)
  RayKind kind = RayKind::primary;
  RayEnd end = RayEnd::hit;
  int depth = 0;
};

std::vector<WindowSegment> project_ray_tree(const RayTree& tree, const ViewTransform& view,
                                            double miss_length);

}  // namespace cgw
