#include "pipeline/screen_scene.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <limits>

#include "accel/frustum.h"
#include "common/cancel.h"
#include "geometry/polygon_area.h"
#include "pipeline/clip.h"

namespace cgw {
namespace {

// Newell's method: a robust normal for a planar polygon (any vertex order, concave too).
// Vertices are taken relative to the first one, so far-from-origin polygons keep their digits.
glm::dvec3 newell_normal(const std::vector<glm::dvec3>& v) {
  glm::dvec3 n{0.0};
  for (std::size_t k = 0; k < v.size(); ++k) {
    const glm::dvec3 a = v[k] - v[0];
    const glm::dvec3 b = v[(k + 1) % v.size()] - v[0];
    n.x += (a.y - b.y) * (a.z + b.z);
    n.y += (a.z - b.z) * (a.x + b.x);
    n.z += (a.x - b.x) * (a.y + b.y);
  }
  return n;
}

DepthPlane depth_plane_from_eye_plane(const ViewTransform& vt, const glm::dvec3& n, double d) {
  const double w = vt.width, h = vt.height;
  const double hw = vt.half_width, hh = vt.half_height;
  const double near = vt.camera.near, far = vt.camera.far;
  if (vt.camera.projection == Projection::perspective) {
    // u = 1/s = dot(n, r(x, y)) / d with r = (x_ndc hw, y_ndc hh, -1); z_w = far (1 - near u) /
    // (far - near).
    const double k = far * near / (far - near);
    const double ux = 2.0 * n.x * hw / w / d;
    const double uy = -2.0 * n.y * hh / h / d;
    const double u0 = (-n.x * hw + n.y * hh - n.z) / d;
    return {-k * ux, -k * uy, far / (far - near) - k * u0};
  }
  // s = (n.x x_e + n.y y_e - d) / n.z with x_e = x_ndc hw, y_e = y_ndc hh; z_w = (s - near)/(far -
  // near).
  const double inv = 1.0 / (n.z * (far - near));
  const double sx = 2.0 * n.x * hw / w;
  const double sy = -2.0 * n.y * hh / h;
  const double s0 = -n.x * hw + n.y * hh - d;
  return {sx * inv, sy * inv, s0 * inv - near / (far - near)};
}

bool plane_is_edge_on(const ViewTransform& vt, const glm::dvec3& n, double d) {
  // Perspective: the plane passes through the eye. Orthographic: it contains the view direction.
  return vt.camera.projection == Projection::perspective ? d == 0.0 : n.z == 0.0;
}

// Clipping keeps every vertex inside the view volume, so window coordinates lie in the image up to
// rounding. A vertex with w ~ 0 (a plane through the eye, near = 1e-9) can divide to infinity or
// NaN; snapping that to the fixed grid would overflow. This margin keeps every product of
// twice_signed_area() far inside int64 (2^20 pixels * 2^8 subpixel steps, squared, is 2^56).
constexpr double kWindowMargin = 1 << 16;
bool snappable(const glm::dvec3& win, const ViewTransform& vt) {
  return std::isfinite(win.x) && std::isfinite(win.y) && std::isfinite(win.z) &&
         win.x >= -kWindowMargin && win.x <= vt.width + kWindowMargin && win.y >= -kWindowMargin &&
         win.y <= vt.height + kWindowMargin;
}

int clamp_to(double v, int lo, int hi) {
  return static_cast<int>(std::clamp(v, static_cast<double>(lo), static_cast<double>(hi)));
}

// Each polygon's object's side of the frustum. An object is a mesh (Polygon::object > 0) or a
// lone polygon; its box is tested once.
std::vector<FrustumSide> classify_objects(const Scene& scene, const ViewTransform& vt,
                                          PipelineCounts& counts) {
  const Frustum frustum(vt);
  std::uint32_t objects = 0;
  for (const Polygon& p : scene.polygons) objects = std::max(objects, p.object);
  std::vector<Aabb> mesh_boxes(objects + 1);
  for (const Polygon& p : scene.polygons) {
    if (p.object != 0) mesh_boxes[p.object].extend(bounds_of(p.vertices));
  }
  FrustumTestCounts tests;
  std::vector<FrustumSide> mesh_sides(objects + 1, FrustumSide::intersecting);
  for (std::uint32_t m = 1; m <= objects; ++m) {
    if (!mesh_boxes[m].empty()) mesh_sides[m] = frustum.classify(mesh_boxes[m], &tests);
  }
  std::vector<FrustumSide> sides;
  sides.reserve(scene.polygons.size());
  for (const Polygon& p : scene.polygons) {
    sides.push_back(p.object != 0 ? mesh_sides[p.object]
                                  : frustum.classify(bounds_of(p.vertices), &tests));
  }
  counts.objects_tested = tests.boxes;
  counts.objects_outside = tests.outside;
  counts.objects_inside = tests.inside;
  counts.objects_intersecting = tests.intersecting;
  counts.frustum_plane_tests = tests.plane_tests;
  return sides;
}

}  // namespace

ScreenScene build_screen_scene(const Scene& scene, int width, int height,
                               const PipelineOptions& options) {
  const auto start = std::chrono::steady_clock::now();
  ScreenScene out;
  out.world = &scene;
  out.options = options;
  out.view = make_view_transform(scene.camera, width, height);
  const ViewTransform& vt = out.view;
  out.counts.polygons_in = scene.polygons.size();
  out.polygons.reserve(scene.polygons.size());
  const std::vector<FrustumSide> sides =
      options.frustum_cull ? classify_objects(scene, vt, out.counts) : std::vector<FrustumSide>{};

  const glm::dmat3 rotation(vt.view);
  std::vector<glm::dvec4> clip;
  std::vector<glm::dvec3> eye;
  for (std::size_t index = 0; index < scene.polygons.size(); ++index) {
    if (index % 1024 == 0) throw_if_cancelled();
    const Polygon& poly = scene.polygons[index];
    const FrustumSide side = sides.empty() ? FrustumSide::intersecting : sides[index];
    if (side == FrustumSide::outside) {
      ++out.counts.polygons_outside;
      ++out.counts.polygons_culled_frustum;
      continue;
    }
    clip.clear();
    eye.clear();
    for (const glm::dvec3& p : poly.vertices) {
      // p - eye first: exact for large, nearby coordinates (Sterbenz), so 1e6 offsets are free.
      const glm::dvec3 e = rotation * (p - scene.camera.eye);
      eye.push_back(e);
      clip.push_back(vt.projection * glm::dvec4(e, 1.0));
    }
    ClipOutcome outcome = ClipOutcome::inside;
    if (side == FrustumSide::inside) {
      ++out.counts.polygons_clip_skipped;
    } else {
      outcome = clip_polygon(clip);
    }
    if (outcome == ClipOutcome::outside) {
      ++out.counts.polygons_outside;
      continue;
    }
    ScreenPolygon sp;
    sp.id = poly.id;
    sp.eye_vertices = eye;
    sp.clipped = outcome == ClipOutcome::clipped;
    // The plane is found in world space and then moved to eye space, so polygons that lie in
    // the same world plane get bit-identical eye planes and depth planes: their depths tie
    // exactly and the lower id wins in every algorithm, instead of rounding noise deciding.
    const glm::dvec3 raw_normal = newell_normal(poly.vertices);
    const double normal_length = glm::length(raw_normal);
    if (!(normal_length > 0.0) || !std::isfinite(normal_length)) {
      // No plane (a self-crossing outline whose signed areas cancel, built in code: the loader
      // drops these as zero-area): it has no depth to compare, so it is not drawn.
      ++out.counts.polygons_degenerate;
      continue;
    }
    const glm::dvec3 world_normal = raw_normal / normal_length;
    // v0 - eye is exact when both are large and close (Sterbenz), so 1e6 offsets cost nothing.
    sp.eye_normal = rotation * world_normal;
    sp.eye_offset = glm::dot(world_normal, poly.vertices[0] - scene.camera.eye);

    // Edge-on first: its window points may not even be finite.
    if (plane_is_edge_on(vt, sp.eye_normal, sp.eye_offset)) {
      ++out.counts.polygons_degenerate;
      continue;
    }
    sp.z_min = std::numeric_limits<double>::infinity();
    sp.z_max = -sp.z_min;
    double x_lo = sp.z_min, y_lo = sp.z_min, x_hi = sp.z_max, y_hi = sp.z_max;
    bool representable = true;
    for (const glm::dvec4& c : clip) {
      const glm::dvec3 win = clip_to_window(vt, c);
      if (!snappable(win, vt)) {
        representable = false;
        break;
      }
      sp.window.push_back(win);
      sp.fixed.push_back(snap_to_grid(win.x, win.y));
      sp.z_min = std::min(sp.z_min, win.z);
      sp.z_max = std::max(sp.z_max, win.z);
      x_lo = std::min(x_lo, win.x), x_hi = std::max(x_hi, win.x);
      y_lo = std::min(y_lo, win.y), y_hi = std::max(y_hi, win.y);
    }
    if (!representable) {
      ++out.counts.polygons_degenerate;
      continue;
    }
    sp.twice_signed_area = twice_signed_area(sp.fixed);
    if (sp.twice_signed_area == 0) {
      ++out.counts.polygons_degenerate;
      continue;
    }
    if (sp.clipped) ++out.counts.polygons_clipped;
    sp.edges = make_raster_edges(sp.fixed);
    sp.depth = depth_plane_from_eye_plane(vt, sp.eye_normal, sp.eye_offset);
    // Sample centres i + 0.5 inside [x_lo, x_hi]; one pixel of slack covers the snapping.
    sp.col_begin = clamp_to(std::floor(x_lo) - 1, 0, width);
    sp.col_end = clamp_to(std::ceil(x_hi) + 1, 0, width);
    sp.row_begin = clamp_to(std::floor(y_lo) - 1, 0, height);
    sp.row_end = clamp_to(std::ceil(y_hi) + 1, 0, height);
    out.polygons.push_back(std::move(sp));
  }
  out.counts.build_ms =
      std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count();
  return out;
}

}  // namespace cgw
