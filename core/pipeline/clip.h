// Clipping in homogeneous coordinates, before the divide (Sutherland-Hodgman against the six
// planes of the canonical view volume -w <= x, y, z <= w). Clipping before the divide is what
// makes polygons crossing the near plane (w <= 0 behind the eye) come out right.
#pragma once

#include <glm/glm.hpp>
#include <vector>

namespace cgw {

enum class ClipOutcome { inside, clipped, outside };

// Clips `polygon` (clip-space vertices) in place. Returns whether it was wholly inside, cut,
// or wholly outside (then `polygon` is empty).
ClipOutcome clip_polygon(std::vector<glm::dvec4>& polygon);

}  // namespace cgw
