#include "raytrace/ray_tree_projection.h"

#include <cmath>

namespace cgw {

namespace {
glm::dvec2 to_window(const ViewTransform& view, const glm::dvec3& eye) {
  const glm::dvec3 w = clip_to_window(view, view.projection * glm::dvec4(eye, 1.0));
  return {w.x, w.y};
}
}  // namespace

std::vector<WindowSegment> project_ray_tree(const RayTree& tree, const ViewTransform& view,
                                            double miss_length) {
  std::vector<WindowSegment> out;
  // In front of the near plane, a little inside it (eye space looks down -z).
  const double near = view.camera.near * (1.0 + 1e-6);
  for (const RayNode& n : tree.nodes) {
    if (n.end == RayEnd::by_weight || n.end == RayEnd::by_depth) continue;
    const bool open_ended = n.end == RayEnd::missed || (n.kind == RayKind::shadow && n.t <= 0.0);
    const double length = open_ended ? miss_length : n.t;
    glm::dvec3 a(view.view * glm::dvec4(n.origin, 1.0));
    glm::dvec3 b(view.view * glm::dvec4(n.origin + length * n.direction, 1.0));
    // Keep the part with -z >= near.
    const bool a_in = -a.z >= near, b_in = -b.z >= near;
    if (!a_in && !b_in) continue;
    if (a_in != b_in) {
      const double s = (-near - a.z) / (b.z - a.z);
      const glm::dvec3 cut = a + s * (b - a);
      (a_in ? b : a) = cut;
    }
    const glm::dvec2 wa = to_window(view, a), wb = to_window(view, b);
    if (!std::isfinite(wa.x) || !std::isfinite(wa.y) || !std::isfinite(wb.x) ||
        !std::isfinite(wb.y))
      continue;
    out.push_back({wa, wb, n.kind, n.end, n.depth});
  }
  return out;
}

}  // namespace cgw
