// The cameras a light sees the scene through, for depth maps (shadow-zbuffer, its GL peer):
//   directional  one orthographic view along the light's direction, just enclosing the scene's
//                bounding sphere
//   point, spot  six 90-degree perspective views along +x, -x, +y, -y, +z, -z (a cube map), from
//                the light's position out to the scene's farthest corner
// A point is looked up in the face whose axis its offset from the light is largest along (ties:
// the first in that order), so every direction belongs to exactly one face.
#pragma once

#include <vector>

#include "pipeline/view_transform.h"
#include "scene/scene.h"

namespace cgw {

struct LightView {
  Camera camera;
  std::string label;  // "directional", "+x" ...
};

std::vector<LightView> light_views(const Scene& scene, const Light& light);
// Which of light_views()'s views holds `point` (0 for a directional light).
std::size_t light_view_of(const Light& light, const glm::dvec3& point);

// Eye-space depth back from window depth (eye_depth_to_window's inverse).
double window_to_eye_depth(const ViewTransform& vt, double window_depth);

}  // namespace cgw
