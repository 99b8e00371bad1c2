// Ray casting in world space, for any origin and direction: the shared service behind shadow rays
// (shadow/), and later reflection and refraction rays. Not a stage: stages call it.
//
// The scene's polygons are triangulated once (geometry/triangulate.h); every triangle keeps the
// polygon it came from. Three casters answer the same two questions:
//   closest(ray)   the nearest hit with t in (t_min, t_max): t, point, normals, uv, polygon
//   occluded(ray)  whether any hit lies in (t_min, t_max) (a shadow ray: the first one found ends
//   it) brute-force    every triangle tested: the reference kdtree         the kd-tree of
//   accel/kdtree.h (SAH, bounded height) over the triangles' boxes bvh-fast       a 4-wide
//   bounding-volume hierarchy walked in float, four boxes and four
//                  triangles at once, with error bounds; every case those cannot decide is handed
//                  to the one test in double (accel/world_rays_fast.h): the kdtree caster's
//                  answers, bit for bit, faster
// All use one triangle test, so they give the same answers: watertight at shared edges (a ray
// through an edge or a vertex shared by two triangles hits exactly one of them, never none), with
// ties in t broken towards the lower polygon id, then the lower triangle index.
//
// Self-intersection: a ray leaving a surface point names that point's polygon in `exclude`, and
// the polygon is skipped (a planar polygon cannot occlude itself), so no offset is needed along
// the ray for it; t_min stays available for an explicit offset.
#pragma once

#include <cstdint>
#include <glm/glm.hpp>
#include <limits>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "scene/scene.h"

namespace cgw {

struct WorldRay {
  glm::dvec3 origin{0.0};
  glm::dvec3 direction{0.0, 0.0, -1.0};  // need not be unit; t is in its units
  double t_min = 0.0;
  double t_max = std::numeric_limits<double>::infinity();
  PolygonId exclude = kBackgroundId;  // a polygon the ray ignores (the one it leaves)
};

struct WorldHit {
  double t = 0.0;
  glm::dvec3 point{0.0};
  glm::dvec3 geometric_normal{0.0};  // unit, the triangle's, facing the ray's origin
  glm::dvec3 shading_normal{
      0.0};                     // unit; the vertex normals interpolated where the polygon has them
  glm::dvec2 uv{0.0};           // the polygon's uv interpolated (0 without uvs)
  glm::dvec2 barycentric{0.0};  // of vertices 1 and 2 of the triangle
  PolygonId polygon = kBackgroundId;
  std::uint32_t triangle = 0;  // index into WorldTriangles::triangles
};

// Plain counts; the caller adds them up per thread.
struct WorldRayCounts {
  std::uint64_t rays = 0;
  std::uint64_t triangle_tests = 0;
  std::uint64_t nodes_visited = 0;  // kdtree only
  WorldRayCounts& operator+=(const WorldRayCounts& o) {
    rays += o.rays, triangle_tests += o.triangle_tests, nodes_visited += o.nodes_visited;
    return *this;
  }
};

// The scene as triangles: vertex indices into the polygon's own vertices.
struct WorldTriangle {
  glm::dvec3 a{0.0}, b{0.0}, c{0.0};
  PolygonId polygon = kBackgroundId;
  std::uint32_t corner[3] = {0, 0, 0};  // which vertices of the polygon a, b, c are
};
struct WorldTriangles {
  const Scene* scene = nullptr;
  std::vector<WorldTriangle> triangles;
};
WorldTriangles world_triangles(const Scene& scene);

class WorldRayCaster {
 public:
  virtual ~WorldRayCaster() = default;
  virtual std::string name() const = 0;
  virtual std::optional<WorldHit> closest(const WorldRay& ray, WorldRayCounts& counts) const = 0;
  virtual bool occluded(const WorldRay& ray, WorldRayCounts& counts) const = 0;
  const WorldTriangles& triangles() const { return triangles_; }

 protected:
  explicit WorldRayCaster(WorldTriangles triangles) : triangles_(std::move(triangles)) {}
  WorldTriangles triangles_;
};

std::unique_ptr<WorldRayCaster> make_brute_force_caster(const Scene& scene);
std::unique_ptr<WorldRayCaster> make_kdtree_caster(const Scene& scene);
// "brute-force", "kdtree" or "bvh-fast"; a UsageError names all three otherwise.
std::unique_ptr<WorldRayCaster> make_world_caster(const std::string& name, const Scene& scene);

}  // namespace cgw
