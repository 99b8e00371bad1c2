// World-space ray casting (accel/world_rays.h): the kd-tree caster gives brute force's hits
// (same polygon, triangle and t) on random soups with the hard rays (axis-parallel directions,
// origins on split planes); the shared triangle test is watertight on shared edges and
// vertices; exclude, t_min and t_max mean what they say; the hit's normals and uv are the
// polygon's; ties go to the lower polygon id.
#include "accel/world_rays.h"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <random>

#include "accel/kdtree.h"
#include "common/options.h"
#include "measure/triangle_soup.h"
#include "world_rays_test_scenes.h"

namespace cgw {
namespace {

using test::add_polygon;
using test::random_direction;

void expect_same_hit(const std::optional<WorldHit>& a, const std::optional<WorldHit>& b,
                     const WorldRay& ray) {
  ASSERT_EQ(a.has_value(), b.has_value())
      << "ray o=(" << ray.origin.x << "," << ray.origin.y << "," << ray.origin.z << ") d=("
      << ray.direction.x << "," << ray.direction.y << "," << ray.direction.z << ")";
  if (!a) return;
  EXPECT_EQ(a->polygon, b->polygon);
  EXPECT_EQ(a->triangle, b->triangle);
  EXPECT_NEAR(a->t, b->t, 1e-12 * std::abs(b->t));
}

// Every plane the caster's tree splits at (the same build over the same boxes).
std::vector<std::pair<int, double>> split_planes(const WorldTriangles& triangles) {
  std::vector<Aabb> boxes;
  for (const WorldTriangle& t : triangles.triangles) {
    Aabb b;
    b.extend(t.a), b.extend(t.b), b.extend(t.c);
    boxes.push_back(b);
  }
  KdTree tree;
  tree.build(boxes);
  std::vector<std::pair<int, double>> planes;
  for (const KdNode& n : tree.nodes()) {
    if (!n.is_leaf()) planes.emplace_back(n.axis(), n.split);
  }
  return planes;
}

TEST(WorldRays, KdTreeGivesBruteForcesHitsOnRandomSoupsWithHardRays) {
  for (std::uint32_t seed : {1u, 2u}) {
    TriangleSoupSpec spec;
    spec.triangles = 1500;
    spec.width = 128;
    spec.height = 96;
    spec.depth_complexity = 6.0;
    spec.seed = seed;
    const Scene soup = make_triangle_soup(spec);
    const auto brute = make_world_caster("brute-force", soup);
    const auto kd = make_world_caster("kdtree", soup);
    const auto planes = split_planes(kd->triangles());
    ASSERT_GT(planes.size(), 10u);
    std::mt19937 rng(seed);
    std::uniform_real_distribution<double> x(-6.0, 6.0), y(-4.0, 4.0), z(-11.0, 0.0);
    std::uniform_int_distribution<std::size_t> pick_plane(0, planes.size() - 1);
    std::uniform_int_distribution<std::size_t> pick_tri(0, kd->triangles().triangles.size() - 1);
    WorldRayCounts brute_counts, kd_counts;
    int hits = 0;
    for (int k = 0; k < 1500; ++k) {
      WorldRay ray;
      ray.origin = {x(rng), y(rng), z(rng)};
      ray.direction = random_direction(rng);
      if (k % 5 == 1) ray.direction[k % 3] = 0.0;  // in a plane of two axes
      if (k % 5 == 2) {                            // along an axis
        ray.direction = glm::dvec3(0.0);
        ray.direction[k % 3] = k % 2 ? 1.0 : -1.0;
      }
      if (k % 3 == 0) {  // the origin on a split plane
        const auto [axis, at] = planes[pick_plane(rng)];
        ray.origin[axis] = at;
        if (k % 2 == 0) ray.direction[axis] = 0.0;  // and running inside it
      }
      if (k % 7 == 0) {  // leaving a surface point, as a secondary ray does
        const WorldTriangle& t = kd->triangles().triangles[pick_tri(rng)];
        ray.origin = (t.a + t.b + t.c) / 3.0;
        ray.exclude = t.polygon;
      }
      if (glm::length(ray.direction) == 0.0) ray.direction = {0.0, 0.0, -1.0};
      const auto a = kd->closest(ray, kd_counts);
      const auto b = brute->closest(ray, brute_counts);
      expect_same_hit(a, b, ray);
      if (b) ++hits;
      EXPECT_EQ(kd->occluded(ray, kd_counts), b.has_value());
    }
    EXPECT_GT(hits, 300);
    EXPECT_LT(kd_counts.triangle_tests * 10, brute_counts.triangle_tests)
        << "the tree should save work";
    EXPECT_GT(kd_counts.nodes_visited, 0u);
    EXPECT_EQ(brute_counts.nodes_visited, 0u);
  }
}

TEST(WorldRays, OccludedAgreesWithClosestAndStopsNoLaterThanIt) {
  TriangleSoupSpec spec;
  spec.triangles = 800;
  spec.width = 64;
  spec.height = 48;
  const Scene soup = make_triangle_soup(spec);
  std::mt19937 rng(11);
  std::uniform_real_distribution<double> t_end(0.1, 8.0);
  for (const std::string name : {"brute-force", "kdtree"}) {
    const auto caster = make_world_caster(name, soup);
    WorldRayCounts closest_counts, occluded_counts;
    for (int k = 0; k < 1000; ++k) {
      WorldRay ray;
      ray.origin = {0.0, 0.0, -6.0};
      ray.direction = random_direction(rng);
      ray.t_max = t_end(rng);  // a shadow ray to a light at a finite distance
      EXPECT_EQ(caster->occluded(ray, occluded_counts),
                caster->closest(ray, closest_counts).has_value())
          << name;
    }
    EXPECT_LE(occluded_counts.triangle_tests, closest_counts.triangle_tests) << name;
  }
}

// Rays from many origins aimed at points exactly on shared edges and at shared vertices: every
// one must hit (never fall into a crack between the two triangles), in both casters.
void expect_no_cracks(const Scene& scene, const std::vector<glm::dvec3>& targets, int origins) {
  std::mt19937 rng(5);
  std::uniform_real_distribution<double> spread(-3.0, 3.0);
  for (const std::string name : {"brute-force", "kdtree"}) {
    const auto caster = make_world_caster(name, scene);
    WorldRayCounts counts;
    int missed = 0, rays = 0;
    for (int o = 0; o < origins; ++o) {
      const double side = o % 2 ? 1.0 : -1.0;  // from both sides
      const glm::dvec3 origin{spread(rng), spread(rng), side * (1.5 + std::abs(spread(rng)))};
      for (const glm::dvec3& target : targets) {
        WorldRay ray;
        ray.origin = origin;
        ray.direction = target - origin;
        ++rays;
        if (!caster->closest(ray, counts)) ++missed;
      }
    }
    EXPECT_EQ(missed, 0) << name << ": " << missed << " of " << rays
                         << " rays through shared edges missed";
  }
}

// Points of segment p q at k / n, 0 < k < n (its ends may be on the polygon's outline, where a
// ray may rightly miss).
void add_edge_points(std::vector<glm::dvec3>& out, const glm::dvec3& p, const glm::dvec3& q,
                     int n) {
  for (int k = 1; k < n; ++k) out.push_back(p + (q - p) * (static_cast<double>(k) / n));
}

TEST(WorldRays, RaysThroughTheSharedEdgeOfATriangulatedQuadAlwaysHit) {
  Scene s;
  // A tilted, irregular quad with coordinates that do not round nicely: two triangles.
  const std::vector<glm::dvec3> quad{
      {-1.1, -0.93, 0.17}, {1.3, -1.07, -0.21}, {0.97, 1.21, 0.33}, {-1.23, 0.89, -0.11}};
  add_polygon(s, quad);
  const WorldTriangles tris = world_triangles(s);
  ASSERT_EQ(tris.triangles.size(), 2u);
  // The diagonal the two triangles share: the corners they have in common.
  std::vector<glm::dvec3> shared;
  for (const glm::dvec3& v : {tris.triangles[0].a, tris.triangles[0].b, tris.triangles[0].c}) {
    for (const glm::dvec3& w : {tris.triangles[1].a, tris.triangles[1].b, tris.triangles[1].c}) {
      if (v == w) shared.push_back(v);
    }
  }
  ASSERT_EQ(shared.size(), 2u);
  std::vector<glm::dvec3> targets;
  add_edge_points(targets, shared[0], shared[1], 200);
  expect_no_cracks(s, targets, 60);
}

TEST(WorldRays, RaysThroughTheSpokesAndCentreOfAFanAlwaysHit) {
  // A fan of separate triangles (one polygon each) around a centre, and one convex 9-gon that
  // ear clipping turns into a fan of its own: rays at the centre, along every spoke, at corners.
  constexpr int kSpokes = 9;
  const glm::dvec3 centre{0.113, -0.071, 0.037};
  std::vector<glm::dvec3> rim;
  for (int k = 0; k < kSpokes; ++k) {
    const double a = 2.0 * std::numbers::pi * k / kSpokes + 0.1;
    // In a tilted plane: seen from the side, a folded fan's spokes would be silhouettes, where a
    // ray may rightly graze past both triangles.
    const double x = std::cos(a), y = std::sin(a);
    rim.push_back(centre + glm::dvec3{x, y, 0.31 * x - 0.17 * y});
  }
  Scene fan;
  for (int k = 0; k < kSpokes; ++k)
    add_polygon(fan, {centre, rim[static_cast<std::size_t>(k)],
                      rim[static_cast<std::size_t>((k + 1) % kSpokes)]});
  std::vector<glm::dvec3> targets{centre};
  for (const glm::dvec3& r : rim) add_edge_points(targets, centre, r, 40);
  expect_no_cracks(fan, targets, 40);

  Scene gon;
  std::vector<glm::dvec3> flat_rim;
  for (const glm::dvec3& r : rim) flat_rim.push_back({r.x, r.y, 0.25 * r.x - 0.15 * r.y + 0.013});
  add_polygon(gon, flat_rim);
  const WorldTriangles tris = world_triangles(gon);
  ASSERT_EQ(tris.triangles.size(), static_cast<std::size_t>(kSpokes - 2));
  std::vector<glm::dvec3> inner;  // every edge of the triangulation that is not on the rim
  for (const WorldTriangle& t : tris.triangles) {
    const std::uint32_t c[3] = {t.corner[0], t.corner[1], t.corner[2]};
    for (int e = 0; e < 3; ++e) {
      const std::uint32_t i = c[e], j = c[(e + 1) % 3];
      const std::uint32_t gap = (i > j ? i - j : j - i);
      if (gap != 1 && gap != kSpokes - 1) add_edge_points(inner, flat_rim[i], flat_rim[j], 40);
    }
  }
  ASSERT_FALSE(inner.empty());
  expect_no_cracks(gon, inner, 40);
}

TEST(WorldRays, AnExcludedPolygonIsSeenThrough) {
  Scene s;
  const PolygonId front = add_polygon(s, {{-1, -1, 0}, {1, -1, 0}, {1, 1, 0}, {-1, 1, 0}});
  const PolygonId back = add_polygon(s, {{-1, -1, -1}, {1, -1, -1}, {1, 1, -1}, {-1, 1, -1}});
  for (const std::string name : {"brute-force", "kdtree"}) {
    const auto caster = make_world_caster(name, s);
    WorldRayCounts counts;
    WorldRay ray;
    ray.origin = {0.2, 0.1, 0.0};  // on the front polygon, leaving it
    ray.direction = {0.0, 0.0, -1.0};
    ray.exclude = front;
    const auto hit = caster->closest(ray, counts);
    ASSERT_TRUE(hit) << name;
    EXPECT_EQ(hit->polygon, back) << name;
    EXPECT_DOUBLE_EQ(hit->t, 1.0) << name;
    ray.exclude = back;
    ray.origin = {0.2, 0.1, 1.0};
    EXPECT_EQ(caster->closest(ray, counts)->polygon, front) << name;
    ray.origin = {0.2, 0.1, -1.0};  // on the back polygon, looking away from the front one
    ray.direction = {0.0, 0.0, -1.0};
    EXPECT_FALSE(caster->closest(ray, counts)) << name;
    EXPECT_FALSE(caster->occluded(ray, counts)) << name;
  }
}

TEST(WorldRays, THitsStrictlyBetweenTMinAndTMax) {
  Scene s;
  add_polygon(s, {{-1, -1, 0}, {1, -1, 0}, {1, 1, 0}, {-1, 1, 0}});
  for (const std::string name : {"brute-force", "kdtree"}) {
    const auto caster = make_world_caster(name, s);
    WorldRayCounts counts;
    WorldRay ray;
    ray.origin = {0.25, 0.3, 1.0};
    ray.direction = {0.0, 0.0, -1.0};  // meets the quad at t = 1 exactly
    ASSERT_TRUE(caster->closest(ray, counts));
    EXPECT_EQ(caster->closest(ray, counts)->t, 1.0);
    ray.t_max = 1.0;
    EXPECT_FALSE(caster->closest(ray, counts)) << name << ": a hit at t_max is outside";
    EXPECT_FALSE(caster->occluded(ray, counts)) << name;
    ray.t_max = std::nextafter(1.0, 2.0);
    EXPECT_TRUE(caster->closest(ray, counts)) << name;
    EXPECT_TRUE(caster->occluded(ray, counts)) << name;
    ray.t_min = 1.0;
    EXPECT_FALSE(caster->closest(ray, counts)) << name << ": a hit at t_min is outside";
    EXPECT_FALSE(caster->occluded(ray, counts)) << name;
    ray.t_min = std::nextafter(1.0, 0.0);
    EXPECT_TRUE(caster->closest(ray, counts)) << name;
  }
}

TEST(WorldRays, TheHitCarriesThePolygonsInterpolatedNormalAndUv) {
  Scene s;
  Polygon p;
  p.id = 1;
  p.vertices = {{0, 0, 0}, {2, 0, 0}, {0, 2, 0}};
  p.normals = {{0, 0, 1}, {1, 0, 1}, {0, 1, 1}};
  p.uvs = {{0.0, 0.0}, {1.0, 0.0}, {0.0, 1.0}};
  s.polygons.push_back(p);
  for (const std::string name : {"brute-force", "kdtree"}) {
    const auto caster = make_world_caster(name, s);
    WorldRayCounts counts;
    WorldRay ray;
    ray.origin = {0.5, 1.0, 3.0};      // barycentrics 0.25 (vertex 1) and 0.5 (vertex 2)
    ray.direction = {0.0, 0.0, -2.0};  // not unit: t in its units
    const auto hit = caster->closest(ray, counts);
    ASSERT_TRUE(hit) << name;
    EXPECT_DOUBLE_EQ(hit->t, 1.5);
    EXPECT_NEAR(glm::length(hit->point - glm::dvec3(0.5, 1.0, 0.0)), 0.0, 1e-15);
    EXPECT_NEAR(hit->barycentric.x, 0.25, 1e-15);
    EXPECT_NEAR(hit->barycentric.y, 0.5, 1e-15);
    EXPECT_NEAR(hit->uv.x, 0.25, 1e-15);
    EXPECT_NEAR(hit->uv.y, 0.5, 1e-15);
    const glm::dvec3 expected = glm::normalize(
        0.25 * glm::dvec3(0, 0, 1) + 0.25 * glm::dvec3(1, 0, 1) + 0.5 * glm::dvec3(0, 1, 1));
    EXPECT_NEAR(glm::length(hit->shading_normal - expected), 0.0, 1e-15) << name;
    EXPECT_NEAR(glm::length(hit->geometric_normal - glm::dvec3(0, 0, 1)), 0.0, 1e-15) << name;
    EXPECT_EQ(hit->polygon, 1u);
    // From below, both normals turn to face the ray's origin.
    ray.origin = {0.5, 1.0, -3.0};
    ray.direction = {0.0, 0.0, 1.0};
    const auto under = caster->closest(ray, counts);
    ASSERT_TRUE(under) << name;
    EXPECT_NEAR(glm::length(under->geometric_normal - glm::dvec3(0, 0, -1)), 0.0, 1e-15) << name;
    EXPECT_NEAR(glm::length(under->shading_normal + expected), 0.0, 1e-15) << name;
  }
  // Without vertex normals or uvs: the geometric normal, uv 0.
  s.polygons[0].normals.clear();
  s.polygons[0].uvs.clear();
  WorldRayCounts counts;
  WorldRay ray;
  ray.origin = {0.5, 1.0, 3.0};
  const auto hit = make_kdtree_caster(s)->closest(ray, counts);
  ASSERT_TRUE(hit);
  EXPECT_EQ(hit->shading_normal, hit->geometric_normal);
  EXPECT_EQ(hit->uv, glm::dvec2(0.0));
}

TEST(WorldRays, CoincidentTrianglesOfTwoPolygonsGoToTheLowerId) {
  Scene s;
  const std::vector<glm::dvec3> tri{{-1.3, -0.7, 0.21}, {1.1, -0.9, -0.13}, {0.2, 1.4, 0.05}};
  add_polygon(s, {{5, 5, 5}, {6, 5, 5}, {5, 6, 5}});  // id 1, out of the way
  const PolygonId lower = add_polygon(s, tri);
  const PolygonId higher = add_polygon(s, tri);
  std::mt19937 rng(3);
  std::uniform_real_distribution<double> spread(-0.3, 0.3);
  for (const std::string name : {"brute-force", "kdtree"}) {
    const auto caster = make_world_caster(name, s);
    WorldRayCounts counts;
    for (int k = 0; k < 100; ++k) {
      WorldRay ray;
      ray.origin = {spread(rng), spread(rng), k % 2 ? 2.0 : -2.0};
      ray.direction = glm::dvec3(spread(rng), spread(rng), 0.0) - ray.origin;
      const auto hit = caster->closest(ray, counts);
      ASSERT_TRUE(hit) << name;
      EXPECT_EQ(hit->polygon, lower) << name;
      ray.exclude = lower;
      EXPECT_EQ(caster->closest(ray, counts)->polygon, higher) << name;
    }
  }
}

TEST(WorldRays, TriangulatesEachPolygonKeepingItsIdAndCorners) {
  Scene s;
  add_polygon(s, {{0, 0, 0}, {1, 0, 0}, {1, 1, 0}});
  add_polygon(s, {{0, 0, 1}, {3, 0, 1}, {3, 1, 1}, {1, 1, 1}, {1, 3, 1}, {0, 3, 1}});  // an L
  const WorldTriangles t = world_triangles(s);
  EXPECT_EQ(t.scene, &s);
  ASSERT_EQ(t.triangles.size(), 1u + 4u);
  EXPECT_EQ(t.triangles[0].polygon, 1u);
  for (std::size_t k = 1; k < t.triangles.size(); ++k) {
    const WorldTriangle& w = t.triangles[k];
    EXPECT_EQ(w.polygon, 2u);
    EXPECT_EQ(w.a, s.polygons[1].vertices[w.corner[0]]);
    EXPECT_EQ(w.b, s.polygons[1].vertices[w.corner[1]]);
    EXPECT_EQ(w.c, s.polygons[1].vertices[w.corner[2]]);
  }
}

TEST(WorldRays, AnUnknownCasterNameListsBoth) {
  Scene s;
  try {
    make_world_caster("bvh", s);
    FAIL() << "expected a UsageError";
  } catch (const UsageError& e) {
    EXPECT_NE(std::string(e.what()).find("brute-force"), std::string::npos);
    EXPECT_NE(std::string(e.what()).find("kdtree"), std::string::npos);
  }
  EXPECT_EQ(make_world_caster("kdtree", s)->name(), "kdtree");
  EXPECT_EQ(make_world_caster("brute-force", s)->name(), "brute-force");
  WorldRayCounts counts;
  EXPECT_FALSE(make_world_caster("kdtree", s)->closest(WorldRay{}, counts));  // an empty scene
}

}  // namespace
}  // namespace cgw
