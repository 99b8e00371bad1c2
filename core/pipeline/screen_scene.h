// The view pipeline shared by all algorithms:
//  1. world -> eye space (camera),
//  2. eye -> clip space (perspective becomes parallel: the canonical view volume),
//  3. clip against the view volume in homogeneous coordinates (near plane included),
//  4. divide and map to the window; snap to the sampling grid (raster/sampling.h).
// Each polygon keeps its id through all of it. The depth of a polygon at any window point comes
// from its plane (exact, the same for every algorithm), not from interpolating clipped vertices.
#pragma once

#include <cstdint>
#include <glm/glm.hpp>
#include <vector>

#include "pipeline/view_transform.h"
#include "raster/sampling.h"
#include "scene/scene.h"

namespace cgw {

// Window depth as an affine function of window position: z_w(x, y) = dzdx x + dzdy y + z0.
// (1/w is affine in window space for a plane, and z_w is affine in 1/w.)
struct DepthPlane {
  double dzdx = 0.0;
  double dzdy = 0.0;
  double z0 = 0.0;
  double at(double x, double y) const { return dzdx * x + dzdy * y + z0; }
  double at_pixel_centre(int i, int j) const { return at(i + 0.5, j + 0.5); }
};

struct ScreenPolygon {
  PolygonId id = kBackgroundId;
  std::vector<glm::dvec3> eye_vertices;  // the whole polygon in eye space, before clipping
  std::vector<glm::dvec3> window;        // clipped vertices: window x, y (pixels) and z_w
  std::vector<FixedPoint> fixed;         // the same x, y snapped to the sampling grid
  std::vector<RasterEdge> edges;         // non-horizontal edges of `fixed`
  DepthPlane depth;
  glm::dvec3 eye_normal{0.0};  // plane in eye space: dot(eye_normal, P) = eye_offset
  double eye_offset = 0.0;
  std::int64_t twice_signed_area = 0;  // on the fixed grid, y down; > 0 is clockwise on screen
  bool clipped = false;                // cut by the view volume
  // Conservative pixel bounds of possibly covered samples, clamped to the image: [begin, end).
  int col_begin = 0, col_end = 0, row_begin = 0, row_end = 0;
  double z_min = 0.0, z_max = 0.0;  // window depth range over the clipped vertices
};

struct PipelineCounts {
  std::uint64_t polygons_in = 0;       // polygons in the scene
  std::uint64_t polygons_clipped = 0;  // cut by a view-volume plane (and kept)
  std::uint64_t polygons_outside = 0;  // wholly outside the view volume
  // No area left on the sampling grid (edge-on, tiny), or window points that are not finite
  // (a vertex at w ~ 0 after clipping with a tiny near distance): not drawn.
  std::uint64_t polygons_degenerate = 0;
  // Frustum culling of whole objects (PipelineOptions::frustum_cull), before any clipping:
  std::uint64_t objects_tested = 0;        // meshes and lone polygons whose box was tested
  std::uint64_t objects_outside = 0;       // dropped with all their polygons
  std::uint64_t objects_inside = 0;        // their polygons skip clipping
  std::uint64_t objects_intersecting = 0;  // clipped polygon by polygon, as without culling
  std::uint64_t frustum_plane_tests = 0;
  std::uint64_t polygons_culled_frustum = 0;  // in outside objects (also in polygons_outside)
  std::uint64_t polygons_clip_skipped = 0;    // in inside objects
  double build_ms = 0.0;                      // time build_screen_scene() took
};

struct PipelineOptions {
  // Test each object's bounding box against the view frustum first (accel/frustum.h): outside
  // objects are dropped unseen, inside ones are not clipped. The polygons that come out are
  // the same as without it (tests/frustum_test.cpp); only the work differs.
  bool frustum_cull = false;
};

struct ScreenScene {
  // The world scene it was built from, for stages that go back to it (frustum culling asked for
  // by an algorithm's `cull` option); null when built from a temporary.
  const Scene* world = nullptr;
  PipelineOptions options;
  ViewTransform view;
  std::vector<ScreenPolygon> polygons;  // in id order
  PipelineCounts counts;
  int width() const { return view.width; }
  int height() const { return view.height; }
};

ScreenScene build_screen_scene(const Scene& scene, int width, int height,
                               const PipelineOptions& options = {});
inline ScreenScene build_screen_scene(const Scene& scene) {
  return build_screen_scene(scene, scene.image.width, scene.image.height);
}
// A temporary scene cannot be pointed to afterwards: `world` stays null.
inline ScreenScene build_screen_scene(Scene&& scene) {
  ScreenScene out = build_screen_scene(scene, scene.image.width, scene.image.height);
  out.world = nullptr;
  return out;
}

}  // namespace cgw
