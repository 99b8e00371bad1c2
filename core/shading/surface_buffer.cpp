#include "shading/surface_buffer.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include "common/bands.h"
#include "scene/vertex_normals.h"
#include "texture/surface_mapping.h"

namespace cgw {

std::string_view to_string(Interpolation i) {
  return i == Interpolation::screen ? "screen" : "perspective";
}

std::optional<Interpolation> interpolation_from_string(std::string_view name) {
  if (name == "perspective") return Interpolation::perspective;
  if (name == "screen") return Interpolation::screen;
  return std::nullopt;
}

glm::dvec3 toward_eye(const Camera& camera, const glm::dvec3& p) {
  if (camera.projection == Projection::orthographic)
    return glm::normalize(camera.eye - camera.target);
  return glm::normalize(camera.eye - p);
}

PolygonGeometry polygon_geometry(const Polygon& polygon, const Camera& camera) {
  PolygonGeometry g;
  g.triangles = triangulate_polygon(polygon.vertices);
  const glm::dvec3 n = newell_normal(polygon.vertices);
  g.plane_normal = glm::length(n) > 0 ? glm::normalize(n) : glm::dvec3(0.0, 0.0, 1.0);
  for (const glm::dvec3& v : polygon.vertices) g.centroid += v;
  g.centroid /= double(polygon.vertices.size());
  // Which side is seen is the same all over a plane (for a perspective camera, the side the eye
  // is on; for an orthographic one, the side the view direction comes from).
  const glm::dvec3 v = camera.projection == Projection::orthographic
                           ? camera.eye - camera.target
                           : camera.eye - polygon.vertices[0];
  g.facing = glm::dot(g.plane_normal, v) < 0 ? -1.0 : 1.0;
  return g;
}

namespace {

// Barycentric weights of p in triangle (a, b, c), p in (or near) its plane; 2D points take z = 0.
glm::dvec3 barycentric(const glm::dvec3& p, const glm::dvec3& a, const glm::dvec3& b,
                       const glm::dvec3& c) {
  const glm::dvec3 v0 = b - a, v1 = c - a, v2 = p - a;
  const double d00 = glm::dot(v0, v0), d01 = glm::dot(v0, v1), d11 = glm::dot(v1, v1);
  const double d20 = glm::dot(v2, v0), d21 = glm::dot(v2, v1);
  const double den = d00 * d11 - d01 * d01;
  if (den == 0.0) return {1.0, 0.0, 0.0};
  const double v = (d11 * d20 - d01 * d21) / den, w = (d00 * d21 - d01 * d20) / den;
  return {1.0 - v - w, v, w};
}

// What every pixel of one polygon shares, made once before the pixels are.
struct PreparedPolygon {
  std::vector<glm::dvec3> space;  // the vertices where weights are taken: eye space, or window x, y
  bool affine = false;            // window space (screen interpolation)
  std::optional<SurfaceMapping> mapping;
};

// The polygon's vertices as the weights are taken in: eye space (perspective-correct), or window
// x, y (screen-affine; not when a vertex is behind the eye, where window space has no meaning:
// such a polygon falls back to eye space).
PreparedPolygon prepare(const ViewTransform& view, const Polygon& polygon, const ScreenPolygon& sp,
                        Interpolation i) {
  PreparedPolygon p;
  p.space = sp.eye_vertices;
  if (!polygon.uvs.empty()) p.mapping.emplace(view, polygon, sp);
  if (i == Interpolation::perspective) return p;
  std::vector<glm::dvec3> window;
  for (const glm::dvec3& e : sp.eye_vertices) {
    const glm::dvec4 clip = view.projection * glm::dvec4(e, 1.0);
    if (!(clip.w > 0)) return p;
    const glm::dvec3 w = clip_to_window(view, clip);
    window.push_back({w.x, w.y, 0.0});
  }
  p.space = std::move(window);
  p.affine = true;
  return p;
}

}  // namespace

SurfaceBuffer build_surface_buffer(const Scene& scene, const ScreenScene& screen,
                                   const VisibilityFrame& visible, Interpolation interpolation,
                                   int threads, SurfaceBuffer b) {
  b.width = visible.width, b.height = visible.height;
  b.interpolation = interpolation;
  const std::size_t n = visible.pixel_count();
  const std::size_t polygons = scene.polygons.size() + 1;
  b.ids = visible.ids;
  b.triangle.assign(n, 0);
  b.weights.assign(n, glm::vec3(0.0f));
  b.position.assign(n, glm::dvec3(0.0));
  b.normal.assign(n, glm::vec3(0.0f));
  b.geometry.assign(polygons, {});
  b.triangle_tests = 0;

  // 1. Every polygon seen, prepared once. The screen scene holds only the polygons that survived
  // clipping and culling, in id order: found by id, not by position.
  std::vector<const ScreenPolygon*> screen_of(polygons, nullptr);
  for (const ScreenPolygon& sp : screen.polygons) {
    if (sp.id < polygons) screen_of[sp.id] = &sp;
  }
  std::vector<char> seen(polygons, 0);
  for (PolygonId id : b.ids) {
    if (id < polygons && screen_of[id]) seen[id] = 1;
  }
  seen[kBackgroundId] = 0;
  std::vector<PreparedPolygon> prepared(polygons);
  bool any_uvs = false;
  for (std::size_t id = 1; id < polygons; ++id) {
    if (!seen[id]) continue;
    const Polygon& polygon = scene.polygons[id - 1];
    b.geometry[id] = polygon_geometry(polygon, scene.camera);
    prepared[id] = prepare(screen.view, polygon, *screen_of[id], interpolation);
    any_uvs = any_uvs || !polygon.uvs.empty();
  }
  for (std::vector<double>* field : {&b.u, &b.v, &b.du_dx, &b.dv_dx, &b.du_dy, &b.dv_dy}) {
    if (any_uvs) {
      field->assign(n, 0.0);
    } else {
      field->clear();
    }
  }
  if (any_uvs) b.u.assign(n, std::numeric_limits<double>::quiet_NaN());

  // 2. Every pixel, in bands of rows.
  std::vector<std::uint64_t> tests(std::size_t(std::max(threads, 1)), 0);
  run_in_bands(b.height, threads, [&](int band, int row_begin, int row_end) {
    std::uint64_t band_tests = 0;
    for (int j = row_begin; j < row_end; ++j) {
      for (int i = 0; i < b.width; ++i) {
        const std::size_t k = visible.index(i, j);
        const PolygonId id = b.ids[k];
        if (id == kBackgroundId || id >= polygons || !seen[id]) continue;
        const Polygon& polygon = scene.polygons[id - 1];
        const ScreenPolygon& sp = *screen_of[id];
        const PreparedPolygon& pp = prepared[id];
        const PolygonGeometry& g = b.geometry[id];
        // The point in the weights' space: the eye ray's hit on the plane, or the pixel centre.
        glm::dvec3 point(i + 0.5, j + 0.5, 0.0);
        if (!pp.affine) {
          const EyeRay ray = eye_ray_through(screen.view, i + 0.5, j + 0.5);
          const double den = glm::dot(sp.eye_normal, ray.direction);
          const double s =
              den != 0.0 ? (sp.eye_offset - glm::dot(sp.eye_normal, ray.origin)) / den : 0.0;
          point = ray.origin + s * ray.direction;
        }
        // The triangle that holds it: the first whose weights are all >= 0, else (a point just
        // outside every triangle, by rounding) the one whose smallest weight is largest.
        double best = -std::numeric_limits<double>::infinity();
        glm::dvec3 best_weights(1.0, 0.0, 0.0);
        for (std::size_t t = 0; t < g.triangles.size(); ++t) {
          ++band_tests;
          const Triangle& c = g.triangles[t];
          const glm::dvec3 w = barycentric(point, pp.space[c[0]], pp.space[c[1]], pp.space[c[2]]);
          const double inside = std::min({w.x, w.y, w.z});
          if (inside > best) {
            best = inside;
            b.triangle[k] = std::uint32_t(t);
            best_weights = w;
          }
          if (inside >= 0) break;
        }
        b.weights[k] = glm::vec3(best_weights);
        // The attributes, from the same weights.
        const Triangle& c = g.triangles[b.triangle[k]];
        const auto mix = [&](const auto& v) {
          return best_weights.x * v[c[0]] + best_weights.y * v[c[1]] + best_weights.z * v[c[2]];
        };
        b.position[k] = mix(polygon.vertices);
        b.normal[k] = glm::vec3(polygon.normals.empty() ? g.facing_normal()
                                                        : g.facing * mix(polygon.normals));
        if (!polygon.uvs.empty()) {
          std::optional<Footprint> f;
          if (!pp.affine) {
            f = pp.mapping->at(i + 0.5, j + 0.5);
          } else {  // uv affine in window space: its derivatives are the weights' steps
            const auto uv_at = [&](const glm::dvec3& at) {
              const glm::dvec3 w = barycentric(at, pp.space[c[0]], pp.space[c[1]], pp.space[c[2]]);
              return w.x * polygon.uvs[c[0]] + w.y * polygon.uvs[c[1]] + w.z * polygon.uvs[c[2]];
            };
            const glm::dvec2 uv = mix(polygon.uvs);
            f = Footprint{uv, uv_at(point + glm::dvec3(1, 0, 0)) - uv_at(point),
                          uv_at(point + glm::dvec3(0, 1, 0)) - uv_at(point)};
          }
          if (f) {
            b.u[k] = f->uv.x, b.v[k] = f->uv.y;
            b.du_dx[k] = f->duv_dx.x, b.dv_dx[k] = f->duv_dx.y;
            b.du_dy[k] = f->duv_dy.x, b.dv_dy[k] = f->duv_dy.y;
          }
        }
      }
    }
    tests[std::size_t(band)] = band_tests;
  });
  for (std::uint64_t t : tests) b.triangle_tests += t;
  return b;
}

}  // namespace cgw
