// World-space ray casting (world_rays.h), in the order a ray is answered:
//  1. triangles: each polygon ear-clipped once (geometry/triangulate.h), keeping its id and
//     which of its vertices are the corners;
//  2. candidates: every triangle (brute force), or the triangles of the kd-tree's leaves the
//     ray passes through, nearest leaf first;
//  3. the one watertight test (world_triangle_test.h) for each candidate not of `exclude`;
//  4. the nearest hit, ties in t to the lower polygon id, then the lower triangle index; the
//     kd-tree walk stops once that hit lies before the next leaf;
//  5. the hit filled in: point, geometric normal facing the origin, shading normal and uv
//     interpolated from the polygon's vertices.
#include "accel/world_rays.h"

#include <cmath>
#include <span>

#include "accel/kdtree.h"
#include "accel/world_rays_detail.h"
#include "accel/world_rays_fast.h"
#include "accel/world_triangle_test.h"
#include "common/options.h"
#include "geometry/triangulate.h"

namespace cgw {
namespace world_rays_detail {

// Step 5.
WorldHit make_hit(const WorldTriangles& triangles, const WorldRay& ray, const Nearest& n) {
  const WorldTriangle& tri = triangles.triangles[n.triangle];
  WorldHit out;
  out.t = n.hit.t;
  out.point = ray.origin + n.hit.t * ray.direction;
  out.polygon = n.polygon;
  out.triangle = n.triangle;
  out.barycentric = {n.hit.b1, n.hit.b2};
  const double b0 = 1.0 - n.hit.b1 - n.hit.b2;
  glm::dvec3 g = glm::cross(tri.b - tri.a, tri.c - tri.a);
  const double g_length = glm::length(g);
  g = g_length > 0.0 ? g / g_length : glm::dvec3(0.0);
  if (glm::dot(g, ray.direction) > 0.0) g = -g;
  out.geometric_normal = g;
  out.shading_normal = g;
  const Polygon* poly = nullptr;
  if (triangles.scene != nullptr && n.polygon != kBackgroundId &&
      n.polygon <= triangles.scene->polygons.size()) {
    poly = &triangles.scene->polygons[n.polygon - 1];
  }
  if (poly != nullptr && !poly->normals.empty()) {
    const glm::dvec3 s = b0 * poly->normals[tri.corner[0]] +
                         n.hit.b1 * poly->normals[tri.corner[1]] +
                         n.hit.b2 * poly->normals[tri.corner[2]];
    const double s_length = glm::length(s);
    if (s_length > 0.0) out.shading_normal = glm::dot(s, g) < 0.0 ? -s / s_length : s / s_length;
  }
  if (poly != nullptr && !poly->uvs.empty()) {
    out.uv = b0 * poly->uvs[tri.corner[0]] + n.hit.b1 * poly->uvs[tri.corner[1]] +
             n.hit.b2 * poly->uvs[tri.corner[2]];
  }
  return out;
}

}  // namespace world_rays_detail

namespace {

using world_rays_detail::boxes_of;
using world_rays_detail::make_hit;
using world_rays_detail::Nearest;
using world_rays_detail::records_of;
using world_rays_detail::TriangleRecord;

// Steps 3 and 4 for one candidate.
inline void test_candidate(const TriangleRecord& r, const RaySpace& space, const WorldRay& ray,
                           Nearest& nearest, std::uint64_t& tests) {
  if (r.polygon == ray.exclude) return;
  ++tests;
  TriangleHit h;
  if (intersect_triangle(space, r.a, r.b, r.c, ray.t_min, ray.t_max, h))
    nearest.offer(h, r.polygon, r.index);
}

inline bool occludes(const TriangleRecord& r, const RaySpace& space, const WorldRay& ray,
                     std::uint64_t& tests) {
  if (r.polygon == ray.exclude) return false;
  ++tests;
  TriangleHit h;
  return intersect_triangle(space, r.a, r.b, r.c, ray.t_min, ray.t_max, h);
}

class BruteForceCaster final : public WorldRayCaster {
 public:
  explicit BruteForceCaster(WorldTriangles triangles)
      : WorldRayCaster(std::move(triangles)), records_(records_of(triangles_)) {}
  std::string name() const override { return "brute-force"; }

  std::optional<WorldHit> closest(const WorldRay& ray, WorldRayCounts& counts) const override {
    ++counts.rays;
    const RaySpace space(ray.origin, ray.direction);
    Nearest nearest;
    for (const TriangleRecord& r : records_)
      test_candidate(r, space, ray, nearest, counts.triangle_tests);
    if (!nearest.found) return std::nullopt;
    return make_hit(triangles_, ray, nearest);
  }

  bool occluded(const WorldRay& ray, WorldRayCounts& counts) const override {
    ++counts.rays;
    const RaySpace space(ray.origin, ray.direction);
    for (const TriangleRecord& r : records_) {
      if (occludes(r, space, ray, counts.triangle_tests)) return true;
    }
    return false;
  }

 private:
  std::vector<TriangleRecord> records_;
};

// Split distances are widened by this (relative) in the walk, as KdTree::traverse does.
constexpr double kTraversalSlack = 1e-12;

class KdTreeCaster final : public WorldRayCaster {
 public:
  explicit KdTreeCaster(WorldTriangles triangles)
      : WorldRayCaster(std::move(triangles)), records_(records_of(triangles_)) {
    const std::vector<Aabb> boxes = boxes_of(records_);
    tree_.build(boxes);  // SAH, rays in any direction, the bounded height: the defaults
    // The records again in leaf order, one per reference: a leaf's triangles are read from one
    // run of memory instead of through its indices.
    leaf_records_.reserve(tree_.primitive_indices().size());
    for (std::uint32_t p : tree_.primitive_indices()) leaf_records_.push_back(records_[p]);
    records_.clear();
    records_.shrink_to_fit();
  }
  std::string name() const override { return "kdtree"; }

  std::optional<WorldHit> closest(const WorldRay& ray, WorldRayCounts& counts) const override {
    ++counts.rays;
    const RaySpace space(ray.origin, ray.direction);
    Nearest nearest;
    std::uint64_t tests = 0;
    counts.nodes_visited += tree_.traverse(
        ray.origin, ray.direction, ray.t_min, ray.t_max,
        [&](std::span<const std::uint32_t> prims, double, double t1) {
          for (const TriangleRecord& r : in_leaf(prims))
            test_candidate(r, space, ray, nearest, tests);
          // Stop once the hit is before where the next leaf can begin (its entry is the split
          // distance less the slack): a hit there, even one tied in t, is then in this leaf too.
          return nearest.found && nearest.hit.t < t1 - 3.0 * kTraversalSlack * (1.0 + std::abs(t1));
        },
        kTraversalSlack);
    counts.triangle_tests += tests;
    if (!nearest.found) return std::nullopt;
    return make_hit(triangles_, ray, nearest);
  }

  bool occluded(const WorldRay& ray, WorldRayCounts& counts) const override {
    ++counts.rays;
    const RaySpace space(ray.origin, ray.direction);
    bool hit = false;
    std::uint64_t tests = 0;
    counts.nodes_visited += tree_.traverse(
        ray.origin, ray.direction, ray.t_min, ray.t_max,
        [&](std::span<const std::uint32_t> prims, double, double) {
          for (const TriangleRecord& r : in_leaf(prims)) {
            if (occludes(r, space, ray, tests)) return hit = true;
          }
          return false;
        },
        kTraversalSlack);
    counts.triangle_tests += tests;
    return hit;
  }

 private:
  std::span<const TriangleRecord> in_leaf(std::span<const std::uint32_t> prims) const {
    return {leaf_records_.data() + (prims.data() - tree_.primitive_indices().data()), prims.size()};
  }

  std::vector<TriangleRecord> records_;       // by triangle (only while building)
  std::vector<TriangleRecord> leaf_records_;  // parallel to tree_.primitive_indices()
  KdTree tree_;
};

}  // namespace

WorldTriangles world_triangles(const Scene& scene) {
  WorldTriangles out;
  out.scene = &scene;
  for (const Polygon& poly : scene.polygons) {
    for (const Triangle& t : triangulate_polygon(poly.vertices)) {
      WorldTriangle w;
      w.a = poly.vertices[t[0]], w.b = poly.vertices[t[1]], w.c = poly.vertices[t[2]];
      w.polygon = poly.id;
      for (int k = 0; k < 3; ++k)
        w.corner[k] = static_cast<std::uint32_t>(t[static_cast<std::size_t>(k)]);
      out.triangles.push_back(w);
    }
  }
  return out;
}

std::unique_ptr<WorldRayCaster> make_brute_force_caster(const Scene& scene) {
  return std::make_unique<BruteForceCaster>(world_triangles(scene));
}

std::unique_ptr<WorldRayCaster> make_kdtree_caster(const Scene& scene) {
  return std::make_unique<KdTreeCaster>(world_triangles(scene));
}

std::unique_ptr<WorldRayCaster> make_world_caster(const std::string& name, const Scene& scene) {
  if (name == "brute-force") return make_brute_force_caster(scene);
  if (name == "kdtree") return make_kdtree_caster(scene);
  if (name == "bvh-fast") return make_fast_bvh_caster(scene);
  throw UsageError("world ray caster '" + name + "': expected brute-force, kdtree or bvh-fast");
}

}  // namespace cgw
