#include "shadow/light_views.h"

#include <algorithm>
#include <cmath>

#include "accel/aabb.h"

namespace cgw {

namespace {
struct CubeFace {
  glm::dvec3 axis, up;
  const char* label;
};
// OpenGL's cube-map orientation.
constexpr CubeFace kFaces[6] = {{{1, 0, 0}, {0, -1, 0}, "+x"}, {{-1, 0, 0}, {0, -1, 0}, "-x"},
                                {{0, 1, 0}, {0, 0, 1}, "+y"},  {{0, -1, 0}, {0, 0, -1}, "-y"},
                                {{0, 0, 1}, {0, -1, 0}, "+z"}, {{0, 0, -1}, {0, -1, 0}, "-z"}};

Aabb scene_box(const Scene& scene) {
  Aabb box;
  for (const Polygon& p : scene.polygons) {
    for (const glm::dvec3& v : p.vertices) box.extend(v);
  }
  if (box.empty()) box.extend(glm::dvec3(0.0));
  return box;
}
}  // namespace

std::vector<LightView> light_views(const Scene& scene, const Light& light) {
  const Aabb box = scene_box(scene);
  const glm::dvec3 centre = box.centre();
  const double radius = std::max(0.5 * glm::length(box.extent()), 1e-9);
  std::vector<LightView> views;
  if (light.kind == LightKind::directional) {
    const glm::dvec3 d = glm::normalize(light.direction);
    Camera c;
    c.projection = Projection::orthographic;
    c.eye = centre - 2.0 * radius * d;
    c.target = centre;
    c.up = std::abs(d.y) < 0.9 ? glm::dvec3(0, 1, 0) : glm::dvec3(1, 0, 0);
    c.ortho_height = 2.0 * radius;
    c.near = 0.5 * radius;
    c.far = 3.5 * radius;
    views.push_back({c, "directional"});
    return views;
  }
  double far = 0.0;
  for (int k = 0; k < 8; ++k) {
    const glm::dvec3 corner(k & 1 ? box.hi.x : box.lo.x, k & 2 ? box.hi.y : box.lo.y,
                            k & 4 ? box.hi.z : box.lo.z);
    far = std::max(far, glm::length(corner - light.position));
  }
  far = std::max(far * 1.01, 1e-6);
  for (const CubeFace& face : kFaces) {
    Camera c;
    c.eye = light.position;
    c.target = light.position + face.axis;
    c.up = face.up;
    c.fovy_deg = 90.0;
    c.near = far * 1e-4;
    c.far = far;
    views.push_back({c, face.label});
  }
  return views;
}

std::size_t light_view_of(const Light& light, const glm::dvec3& point) {
  if (light.kind == LightKind::directional) return 0;
  const glm::dvec3 d = point - light.position;
  const glm::dvec3 a = glm::abs(d);
  if (a.x >= a.y && a.x >= a.z) return d.x >= 0 ? 0 : 1;
  if (a.y >= a.z) return d.y >= 0 ? 2 : 3;
  return d.z >= 0 ? 4 : 5;
}

double window_to_eye_depth(const ViewTransform& vt, double z) {
  const double n = vt.camera.near, f = vt.camera.far;
  if (vt.camera.projection == Projection::perspective) return n / (1.0 - z * (f - n) / f);
  return n + z * (f - n);
}

}  // namespace cgw
