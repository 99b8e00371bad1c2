#include "accel/screen_ray_caster.h"

#include <cmath>
#include <limits>

#include "pipeline/ray_depth.h"

namespace cgw {
namespace {

// Window depths of two polygons closer than this are decided by the exact rule, never by the
// leaf order (window depth is rounded; its error is far below this).
constexpr double kDepthMargin = 1e-9;

std::vector<Aabb> window_boxes(const ScreenScene& scene) {
  std::vector<Aabb> boxes;
  boxes.reserve(scene.polygons.size());
  for (const ScreenPolygon& p : scene.polygons) boxes.push_back(window_box(p));
  return boxes;
}

}  // namespace

Aabb window_box(const ScreenPolygon& polygon) {
  Aabb box;
  for (const FixedPoint& f : polygon.fixed) {
    box.extend(glm::dvec3(to_pixels(f.x), to_pixels(f.y), 0.0));
  }
  const double snap_slope =
      (std::abs(polygon.depth.dzdx) + std::abs(polygon.depth.dzdy)) / kSubpixelSteps;
  box.lo.z = polygon.z_min - snap_slope - kDepthMargin;
  box.hi.z = polygon.z_max + snap_slope + kDepthMargin;
  return box;
}

ScreenRayCaster::ScreenRayCaster(const ScreenScene& scene, const KdTreeOptions& options)
    : scene_(scene) {
  const std::vector<Aabb> boxes = window_boxes(scene);
  KdTreeOptions o = options;
  // Rays sit one pixel apart in x and y: no cell narrower than that along them.
  o.min_split_extent = glm::max(o.min_split_extent, glm::dvec3(1.0, 1.0, 0.0));
  tree_.build(boxes, o);
}

ScreenHit ScreenRayCaster::cast(int i, int j, std::vector<std::uint32_t>& mailbox,
                                std::uint32_t ray_number, RayWork& work) const {
  const EyeRay ray = sample_ray(scene_.view, i, j);
  ScreenHit best;
  double best_window_depth = std::numeric_limits<double>::infinity();
  auto visit = [&](std::span<const std::uint32_t> prims, double, double t1) {
    for (std::uint32_t k : prims) {
      if (mailbox[k] == ray_number) continue;
      mailbox[k] = ray_number;
      ++work.primitives_tested;
      const ScreenPolygon& poly = scene_.polygons[k];
      // The pixel bounds reject cheaply; they never change covers_sample()'s answer.
      if (i < poly.col_begin || i >= poly.col_end || j < poly.row_begin || j >= poly.row_end) continue;
      if (!covers_sample(poly.edges, i, j)) continue;
      ++best.hits;
      const double s = ray_depth(poly, ray);
      if (best.id == kBackgroundId || depth_wins(s, poly.id, best.eye_depth, best.id)) {
        best.id = poly.id;
        best.polygon = k;
        best.eye_depth = s;
        best_window_depth = poly.depth.at_pixel_centre(i, j);
      }
    }
    // Every polygon not yet tested lies in later leaves, at window depth >= t1 (less slack).
    return best.id != kBackgroundId && best_window_depth < t1 - kDepthMargin;
  };
  const glm::dvec3 origin(i + 0.5, j + 0.5, 0.0), direction(0.0, 0.0, 1.0);
  constexpr double kInfinity = std::numeric_limits<double>::infinity();
  work.nodes_visited += tree_.traverse(origin, direction, -kInfinity, kInfinity, visit);
  return best;
}

ScreenHit ScreenRayCaster::cast(int i, int j, RayWork& work) const {
  std::vector<std::uint32_t> mailbox(scene_.polygons.size(), 0);
  return cast(i, j, mailbox, 1, work);
}

PickResult pick(const ScreenRayCaster& caster, int i, int j) {
  PickResult result;
  result.hit = caster.cast(i, j, result.work);
  if (result.hit.id == kBackgroundId) return result;
  const ViewTransform& vt = caster.scene().view;
  const EyeRay ray = sample_ray(vt, i, j);
  const glm::dvec3 eye_point = ray.origin + result.hit.eye_depth * ray.direction;
  // Eye space is the world moved by -eye and turned by R: world = eye + R^T * eye_point.
  result.world_point = vt.camera.eye + glm::transpose(glm::dmat3(vt.view)) * eye_point;
  result.distance = glm::length(eye_point);
  return result;
}

}  // namespace cgw
