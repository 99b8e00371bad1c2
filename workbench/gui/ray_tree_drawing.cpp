// The ray-tree inspector's picture: the hovered pixel's rays over the pane's image, each a line
// from where it starts to what it met, coloured by kind (raytrace/ray_tree_projection.h).
#include <algorithm>

#include "accel/aabb.h"
#include "gui/pane_output.h"
#include "raytrace/ray_tree_projection.h"

namespace cgw::gui {

namespace {
ImU32 color_of(const WindowSegment& s) {
  switch (s.kind) {
    case RayKind::primary:
      return IM_COL32(255, 255, 255, 255);
    case RayKind::reflected:
      return IM_COL32(64, 224, 255, 255);
    case RayKind::refracted:
      return IM_COL32(255, 160, 32, 255);
    case RayKind::shadow:
      return s.end == RayEnd::light_hidden ? IM_COL32(255, 64, 64, 255)
                                           : IM_COL32(255, 240, 64, 255);
  }
  return IM_COL32(255, 255, 255, 255);
}

// How far a ray that hit nothing is drawn: across the scene.
double scene_size(const Scene* scene) {
  if (!scene) return 1.0;
  Aabb box;
  for (const Polygon& p : scene->polygons) {
    for (const glm::dvec3& v : p.vertices) box.extend(v);
  }
  return box.empty() ? 1.0 : std::max(glm::length(box.hi - box.lo), 1e-9);
}
}  // namespace

void draw_ray_tree(const RayTree& tree, const ScreenScene& screen, const ImageCanvas& canvas,
                   const Scene* scene) {
  for (const WindowSegment& s : project_ray_tree(tree, screen.view, scene_size(scene))) {
    // Deeper rays thinner, so that the first bounces stand out.
    const float thickness = std::max(1.0f, 2.5f - 0.5f * float(s.depth));
    canvas.draw->AddLine(canvas.at(s.a.x, s.a.y), canvas.at(s.b.x, s.b.y), IM_COL32(0, 0, 0, 160),
                         thickness + 2.0f);
    canvas.draw->AddLine(canvas.at(s.a.x, s.a.y), canvas.at(s.b.x, s.b.y), color_of(s), thickness);
    if (s.kind != RayKind::shadow && s.end == RayEnd::hit)
      canvas.draw->AddCircleFilled(canvas.at(s.b.x, s.b.y), thickness + 1.5f, color_of(s));
  }
}

}  // namespace cgw::gui
