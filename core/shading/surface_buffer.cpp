#include "shading/surface_buffer.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include "scene/vertex_normals.h"
#include "texture/surface_mapping.h"

namespace cgw {

std::string_view to_string(Interpolation i) { return i == Interpolation::screen ? "screen" : "perspective"; }

std::optional<Interpolation> interpolation_from_string(std::string_view name) {
  if (name == "perspective") return Interpolation::perspective;
  if (name == "screen") return Interpolation::screen;
  return std::nullopt;
}

PolygonGeometry polygon_geometry(const Polygon& polygon) {
  PolygonGeometry g;
  g.triangles = triangulate_polygon(polygon.vertices);
  const glm::dvec3 n = newell_normal(polygon.vertices);
  g.plane_normal = glm::length(n) > 0 ? glm::normalize(n) : glm::dvec3(0.0, 0.0, 1.0);
  for (const glm::dvec3& v : polygon.vertices) g.centroid += v;
  g.centroid /= double(polygon.vertices.size());
  return g;
}

glm::dvec3 toward_eye(const Camera& camera, const glm::dvec3& p) {
  if (camera.projection == Projection::orthographic) return glm::normalize(camera.eye - camera.target);
  return glm::normalize(camera.eye - p);
}

namespace {

// Barycentric weights of p in triangle (a, b, c), p in (or near) its plane; 2D points take z = 0.
glm::dvec3 barycentric(const glm::dvec3& p, const glm::dvec3& a, const glm::dvec3& b, const glm::dvec3& c) {
  const glm::dvec3 v0 = b - a, v1 = c - a, v2 = p - a;
  const double d00 = glm::dot(v0, v0), d01 = glm::dot(v0, v1), d11 = glm::dot(v1, v1);
  const double d20 = glm::dot(v2, v0), d21 = glm::dot(v2, v1);
  const double den = d00 * d11 - d01 * d01;
  if (den == 0.0) return {1.0, 0.0, 0.0};
  const double v = (d11 * d20 - d01 * d21) / den, w = (d00 * d21 - d01 * d20) / den;
  return {1.0 - v - w, v, w};
}

// The polygon's vertices as the weights are taken in: eye space (perspective-correct), or window
// x, y (screen-affine; nullopt when a vertex is behind the eye, where window space has no meaning).
std::optional<std::vector<glm::dvec3>> weight_space(const ViewTransform& view, const ScreenPolygon& sp,
                                                    Interpolation interpolation) {
  if (interpolation == Interpolation::perspective) return sp.eye_vertices;
  std::vector<glm::dvec3> out;
  for (const glm::dvec3& e : sp.eye_vertices) {
    const glm::dvec4 clip = view.projection * glm::dvec4(e, 1.0);
    if (!(clip.w > 0)) return std::nullopt;
    const glm::dvec3 w = clip_to_window(view, clip);
    out.push_back({w.x, w.y, 0.0});
  }
  return out;
}

}  // namespace

SurfaceBuffer build_surface_buffer(const Scene& scene, const ScreenScene& screen, const VisibilityFrame& visible,
                                   Interpolation interpolation) {
  SurfaceBuffer b;
  b.width = visible.width, b.height = visible.height;
  b.interpolation = interpolation;
  const std::size_t n = visible.pixel_count();
  b.ids = visible.ids;
  b.corners.assign(n, {0, 0, 0});
  b.weights.assign(n, glm::dvec3(0.0));
  b.position.assign(n, glm::dvec3(0.0));
  b.normal.assign(n, glm::dvec3(0.0));
  b.face_normal.assign(n, glm::dvec3(0.0));
  b.uv.assign(n, glm::dvec2(0.0));
  b.duv_dx.assign(n, glm::dvec2(0.0));
  b.duv_dy.assign(n, glm::dvec2(0.0));
  b.material.assign(n, -1);
  b.geometry.assign(scene.polygons.size() + 1, {});

  // Per polygon, once: its triangles, plane, and the vertices in the space weights are taken in.
  std::vector<std::optional<std::vector<glm::dvec3>>> space(scene.polygons.size() + 1);
  std::vector<std::optional<SurfaceMapping>> mapping(scene.polygons.size() + 1);
  std::vector<bool> prepared(scene.polygons.size() + 1, false), affine(scene.polygons.size() + 1, false);

  for (int j = 0; j < b.height; ++j) {
    for (int i = 0; i < b.width; ++i) {
      const std::size_t k = visible.index(i, j);
      const PolygonId id = b.ids[k];
      if (id == kBackgroundId || id > scene.polygons.size()) continue;
      const Polygon& polygon = scene.polygons[id - 1];
      const ScreenPolygon& sp = screen.polygons[id - 1];
      if (!prepared[id]) {
        prepared[id] = true;
        b.geometry[id] = polygon_geometry(polygon);
        space[id] = weight_space(screen.view, sp, interpolation);
        affine[id] = interpolation == Interpolation::screen && space[id].has_value();
        if (!space[id]) space[id] = sp.eye_vertices;  // behind the eye: no window form, fall back
        if (!polygon.uvs.empty()) mapping[id].emplace(screen.view, polygon, sp);
      }
      const PolygonGeometry& g = b.geometry[id];
      // 1-2. The point in the weights' space: the eye ray's hit on the plane, or the pixel centre.
      glm::dvec3 point(i + 0.5, j + 0.5, 0.0);
      if (!affine[id]) {
        const EyeRay ray = eye_ray_through(screen.view, i + 0.5, j + 0.5);
        const double den = glm::dot(sp.eye_normal, ray.direction);
        const double s = den != 0.0 ? (sp.eye_offset - glm::dot(sp.eye_normal, ray.origin)) / den : 0.0;
        point = ray.origin + s * ray.direction;
      }
      // 3. The triangle that holds it: the one whose smallest weight is largest (a point on a
      // shared edge goes to the first, and one just outside every triangle, by rounding, to the
      // nearest).
      const std::vector<glm::dvec3>& v = *space[id];
      double best = -std::numeric_limits<double>::infinity();
      for (const Triangle& t : g.triangles) {
        ++b.triangle_tests;
        const glm::dvec3 w = barycentric(point, v[t[0]], v[t[1]], v[t[2]]);
        const double inside = std::min({w.x, w.y, w.z});
        if (inside > best) {
          best = inside;
          b.corners[k] = {std::uint32_t(t[0]), std::uint32_t(t[1]), std::uint32_t(t[2])};
          b.weights[k] = w;
        }
        if (inside >= 0) break;
      }
      // 4. The attributes.
      b.position[k] = b.interpolate(k, polygon.vertices);
      const glm::dvec3 eye = toward_eye(scene.camera, b.position[k]);
      const double facing = glm::dot(g.plane_normal, eye) < 0 ? -1.0 : 1.0;
      b.face_normal[k] = facing * g.plane_normal;
      b.normal[k] = polygon.normals.empty() ? b.face_normal[k] : facing * b.interpolate(k, polygon.normals);
      b.material[k] = polygon.material;
      if (!polygon.uvs.empty()) {
        b.uv[k] = b.interpolate(k, polygon.uvs);
        if (const auto f = mapping[id]->at(i + 0.5, j + 0.5)) {
          b.duv_dx[k] = f->duv_dx;
          b.duv_dy[k] = f->duv_dy;
        }
      }
    }
  }
  return b;
}

}  // namespace cgw
