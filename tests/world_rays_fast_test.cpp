// The fast world-space caster ("bvh-fast", accel/world_rays_fast.h) against the readable
// kd-tree caster: every field of every hit identical (t bit for bit), and the same occlusion
// answers, on random soups with random rays and on the rays where a float test is ambiguous —
// through shared edges and vertices, axis-parallel, leaving a surface with `exclude`, grazing,
// t_min or t_max exactly at a hit, coincident triangles of two polygons — and far from the
// origin (coordinates offset by 10^6), where float keeps few bits of a coordinate.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <random>
#include <sstream>

#include "accel/world_rays.h"
#include "common/options.h"
#include "measure/triangle_soup.h"
#include "world_rays_test_scenes.h"

namespace cgw {
namespace {

using test::add_polygon;
using test::random_direction;

std::string describe(const WorldRay& r) {
  std::ostringstream s;
  s.precision(17);
  s << "o=(" << r.origin.x << "," << r.origin.y << "," << r.origin.z << ") d=(" << r.direction.x
    << "," << r.direction.y << "," << r.direction.z << ") t=(" << r.t_min << "," << r.t_max
    << ") exclude=" << r.exclude;
  return s.str();
}

// The two casters over one scene, compared ray by ray.
struct Pair {
  std::unique_ptr<WorldRayCaster> readable, fast;
  WorldRayCounts readable_counts, fast_counts;
  int rays = 0, hits = 0, differing = 0;

  explicit Pair(const Scene& scene)
      : readable(make_world_caster("kdtree", scene)), fast(make_world_caster("bvh-fast", scene)) {}

  // Returns the readable caster's hit.
  std::optional<WorldHit> check(const WorldRay& ray) {
    ++rays;
    const std::optional<WorldHit> a = readable->closest(ray, readable_counts);
    const std::optional<WorldHit> b = fast->closest(ray, fast_counts);
    const bool occluded_a = readable->occluded(ray, readable_counts);
    const bool occluded_b = fast->occluded(ray, fast_counts);
    bool same = a.has_value() == b.has_value() && occluded_a == occluded_b;
    if (same && a) {
      same = a->t == b->t && a->point == b->point && a->geometric_normal == b->geometric_normal &&
             a->shading_normal == b->shading_normal && a->uv == b->uv &&
             a->barycentric == b->barycentric && a->polygon == b->polygon &&
             a->triangle == b->triangle;
    }
    if (a) ++hits;
    if (!same && ++differing <= 5) {
      ADD_FAILURE() << "casters differ on " << describe(ray) << ": readable "
                    << (a ? std::to_string(a->triangle) + " t=" + std::to_string(a->t)
                          : std::string("miss"))
                    << (occluded_a ? " occluded" : " free") << ", fast "
                    << (b ? std::to_string(b->triangle) + " t=" + std::to_string(b->t)
                          : std::string("miss"))
                    << (occluded_b ? " occluded" : " free");
    }
    return a;
  }

  // The ray, and the same ray with t_max and then t_min exactly at its hit and one step either
  // side of it: the interval's ends, where the float test cannot decide.
  void check_with_ends(const WorldRay& ray) {
    const std::optional<WorldHit> h = check(ray);
    if (!h) return;
    for (const double t :
         {h->t, std::nextafter(h->t, 0.0), std::nextafter(h->t, 2.0 * h->t + 1.0)}) {
      WorldRay r = ray;
      r.t_max = t;
      check(r);
      r = ray;
      r.t_min = t;
      check(r);
    }
  }
};

Scene soup(std::size_t n, std::uint32_t seed, double depth_complexity) {
  TriangleSoupSpec spec;
  spec.triangles = n;
  spec.width = 128;
  spec.height = 96;
  spec.depth_complexity = depth_complexity;
  spec.seed = seed;
  return make_triangle_soup(spec);
}

Scene offset(Scene s, const glm::dvec3& by) {
  for (Polygon& p : s.polygons) {
    for (glm::dvec3& v : p.vertices) v += by;
  }
  return s;
}

// Random rays of every kind the readable tests use, around `centre`.
void random_rays(Pair& pair, const glm::dvec3& centre, std::uint32_t seed, int count) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> x(-6.0, 6.0), y(-4.0, 4.0), z(-11.0, 0.0);
  const WorldTriangles& tris = pair.readable->triangles();
  std::uniform_int_distribution<std::size_t> pick(0, tris.triangles.size() - 1);
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  for (int k = 0; k < count; ++k) {
    WorldRay ray;
    ray.origin = centre + glm::dvec3{x(rng), y(rng), z(rng)};
    ray.direction = random_direction(rng);
    if (k % 5 == 1) ray.direction[k % 3] = 0.0;  // in a plane of two axes
    if (k % 5 == 2) {                            // along an axis
      ray.direction = glm::dvec3(0.0);
      ray.direction[k % 3] = k % 2 ? 1.0 : -1.0;
    }
    if (k % 3 == 0) {  // leaving a surface point, as a secondary ray does
      const WorldTriangle& t = tris.triangles[pick(rng)];
      const double s = std::sqrt(unit(rng)), u = unit(rng);
      ray.origin = (1.0 - s) * t.a + s * (1.0 - u) * t.b + s * u * t.c;
      ray.exclude = t.polygon;
    }
    if (k % 4 == 0) {  // aimed exactly at a vertex, or at a point of an edge
      const WorldTriangle& t = tris.triangles[pick(rng)];
      const glm::dvec3 target = k % 8 == 0 ? t.b : t.a + (t.c - t.a) * unit(rng);
      ray.direction = target - ray.origin;
    }
    if (glm::length(ray.direction) == 0.0) ray.direction = {0.0, 0.0, -1.0};
    if (k % 6 == 0) {
      pair.check_with_ends(ray);
    } else {
      pair.check(ray);
    }
  }
}

TEST(WorldRaysFast, GivesTheReadableCastersHitsOnRandomSoups) {
  for (const std::uint32_t seed : {1u, 2u}) {
    const Scene s = soup(2000, seed, 6.0);
    Pair pair(s);
    random_rays(pair, glm::dvec3(0.0), seed, 3000);
    EXPECT_EQ(pair.differing, 0) << "of " << pair.rays;
    EXPECT_GT(pair.hits, pair.rays / 5);
    EXPECT_EQ(pair.fast_counts.rays, pair.readable_counts.rays);
    EXPECT_GT(pair.fast_counts.nodes_visited, 0u);
    EXPECT_GT(pair.fast_counts.triangle_tests, 0u);
    const auto all_tests =
        static_cast<std::uint64_t>(pair.rays) * 2 * pair.fast->triangles().triangles.size();
    EXPECT_LT(pair.fast_counts.triangle_tests * 10, all_tests) << "the tree should save work";
  }
}

TEST(WorldRaysFast, GivesTheReadableCastersHitsFarFromTheOrigin) {
  const glm::dvec3 far{1e6, -1e6, 1e6};
  const Scene s = offset(soup(1500, 3, 6.0), far);
  Pair pair(s);
  random_rays(pair, far, 3, 2000);
  EXPECT_EQ(pair.differing, 0) << "of " << pair.rays;
  EXPECT_GT(pair.hits, pair.rays / 5);
}

// A closed, folded height field of quads (each one polygon, two triangles) and its vertices:
// rays through its shared edges and vertices, and grazing along it.
TEST(WorldRaysFast, GivesTheReadableCastersHitsThroughSharedEdgesVerticesAndGrazing) {
  for (const glm::dvec3 at : {glm::dvec3(0.0), glm::dvec3(1e6, 1e6, -1e6)}) {
    constexpr int kGrid = 12;
    std::mt19937 rng(7);
    std::uniform_real_distribution<double> bump(-0.3, 0.3);
    std::vector<glm::dvec3> grid;
    for (int j = 0; j <= kGrid; ++j) {
      for (int i = 0; i <= kGrid; ++i) {
        // Every third row flat, so that rays can graze a plane of several quads.
        const double h = j % 3 == 0 ? 0.0 : bump(rng);
        grid.push_back(at + glm::dvec3{0.37 * i - 2.1, 0.41 * j - 2.3, h});
      }
    }
    const auto vertex = [&](int i, int j) {
      return grid[static_cast<std::size_t>(j * (kGrid + 1) + i)];
    };
    Scene s;
    for (int j = 0; j < kGrid; ++j) {
      for (int i = 0; i < kGrid; ++i) {
        add_polygon(s, {vertex(i, j), vertex(i + 1, j), vertex(i + 1, j + 1), vertex(i, j + 1)});
      }
    }
    Pair pair(s);
    std::uniform_real_distribution<double> spread(-3.0, 3.0), unit(0.0, 1.0);
    const WorldTriangles& tris = pair.readable->triangles();
    for (int k = 0; k < 1500; ++k) {
      const WorldTriangle& t = tris.triangles[static_cast<std::size_t>(k) % tris.triangles.size()];
      const glm::dvec3 target =
          k % 3 == 0 ? t.a : (k % 3 == 1 ? t.a + (t.b - t.a) * unit(rng) : t.b + (t.c - t.b) * 0.5);
      WorldRay ray;
      ray.origin = at + glm::dvec3{spread(rng), spread(rng),
                                   (k % 2 ? 1.0 : -1.0) * (0.5 + std::abs(spread(rng)))};
      if (k % 5 == 0)
        ray.origin = {target.x, target.y, ray.origin.z};  // along z, exactly through it
      ray.direction = target - ray.origin;
      pair.check_with_ends(ray);
    }
    // Grazing: in the plane of a flat row (z = at.z exactly), and tilted out of it by a hair.
    for (int k = 0; k < 600; ++k) {
      WorldRay ray;
      const double row = 0.41 * 3 * (k % 4) - 2.3;
      ray.origin = at + glm::dvec3{-3.0, row + 0.05 * spread(rng), 0.0};
      ray.direction = {1.0, 0.1 * spread(rng), 0.0};
      if (k % 3 == 1) ray.direction.z = 1e-9 * spread(rng);
      if (k % 3 == 2) ray.origin.z += 1e-12 * spread(rng) * (1.0 + std::abs(at.z));
      pair.check_with_ends(ray);
    }
    EXPECT_EQ(pair.differing, 0) << "of " << pair.rays;
    EXPECT_GT(pair.hits, 1000);
  }
}

TEST(WorldRaysFast, GivesTheReadableCastersHitsOnCoincidentTrianglesOfTwoPolygons) {
  // A soup, and every triangle again as another polygon (half of them with the winding turned):
  // each hit is a tie in t, decided by the polygon id.
  const Scene base = soup(600, 5, 4.0);
  Scene s = base;
  for (const Polygon& p : base.polygons) {
    std::vector<glm::dvec3> v = p.vertices;
    if (p.id % 2 == 0) std::reverse(v.begin(), v.end());
    add_polygon(s, v);
  }
  Pair pair(s);
  random_rays(pair, glm::dvec3(0.0), 5, 1500);
  EXPECT_EQ(pair.differing, 0) << "of " << pair.rays;
  EXPECT_GT(pair.hits, 200);
}

TEST(WorldRaysFast, IsNamedAndListedWithTheOthers) {
  Scene s;
  try {
    make_world_caster("bvh", s);
    FAIL() << "expected a UsageError";
  } catch (const UsageError& e) {
    EXPECT_NE(std::string(e.what()).find("bvh-fast"), std::string::npos);
  }
  EXPECT_EQ(make_world_caster("bvh-fast", s)->name(), "bvh-fast");
  WorldRayCounts counts;
  EXPECT_FALSE(make_world_caster("bvh-fast", s)->closest(WorldRay{}, counts));  // an empty scene
  EXPECT_FALSE(make_world_caster("bvh-fast", s)->occluded(WorldRay{}, counts));
  // A ray with no direction, or one starting at infinity, is answered (in double) as the
  // readable caster answers it.
  add_polygon(s, {{-1, -1, 0}, {1, -1, 0}, {0, 1, 0}});
  Pair pair(s);
  WorldRay ray;
  ray.direction = glm::dvec3(0.0);
  pair.check(ray);
  ray.direction = {0.0, 0.0, -1.0};
  ray.origin = {0.0, 0.0, std::numeric_limits<double>::infinity()};
  pair.check(ray);
  ray.origin = {0.1, 0.2, 1e30};  // beyond float's range
  pair.check(ray);
  ray.direction = {1e-300, 2e-300, -3e-300};  // tiny, but a direction
  ray.origin = {0.1, 0.2, 1.0};
  pair.check(ray);
  EXPECT_EQ(pair.differing, 0);
}

}  // namespace
}  // namespace cgw
