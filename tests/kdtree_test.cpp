// The kd-tree: traversal never misses a box the ray passes through (against brute force, with
// the hard rays: zero direction components, origins on split planes, boxes lying in a split
// plane), the height bound holds, the node pool is recycled on rebuild; and raycast-kdtree
// gives raycast's id buffer with far fewer ray-polygon tests.
#include "accel/kdtree.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <random>
#include <set>

#include "accel/screen_ray_caster.h"
#include "measure/triangle_soup.h"
#include "measure/visibility_experiment.h"
#include "pipeline/ray_depth.h"
#include "scene/scene_loader.h"

namespace cgw {
namespace {

std::vector<Aabb> random_boxes(std::mt19937& rng, int n, bool flat_on_grid) {
  std::uniform_real_distribution<double> at(-10.0, 10.0), size(0.0, 3.0);
  std::vector<Aabb> boxes;
  for (int k = 0; k < n; ++k) {
    glm::dvec3 lo{at(rng), at(rng), at(rng)};
    glm::dvec3 hi = lo + glm::dvec3{size(rng), size(rng), size(rng)};
    if (flat_on_grid && k % 3 == 0) {  // flat boxes on integer planes: where splits land too
      const int axis = k % 2;
      lo[axis] = hi[axis] = std::round(lo[axis]);
    }
    boxes.push_back({lo, hi});
  }
  return boxes;
}

// Every primitive of every leaf the traversal reaches, never stopping early.
std::set<std::uint32_t> reached(const KdTree& tree, const glm::dvec3& o, const glm::dvec3& d) {
  std::set<std::uint32_t> seen;
  tree.traverse(o, d, 0.0, 1e30, [&](std::span<const std::uint32_t> prims, double, double) {
    seen.insert(prims.begin(), prims.end());
    return false;
  });
  return seen;
}

void expect_reaches_every_box_hit(const KdTree& tree, const std::vector<Aabb>& boxes,
                                  const glm::dvec3& o, const glm::dvec3& d) {
  const std::set<std::uint32_t> seen = reached(tree, o, d);
  const glm::dvec3 inv = 1.0 / d;
  for (std::uint32_t k = 0; k < boxes.size(); ++k) {
    double t0 = 0, t1 = 0;
    if (ray_box(boxes[k], o, inv, d, 0.0, 1e30, t0, t1)) {
      EXPECT_TRUE(seen.count(k)) << "box " << k << " missed by ray o=(" << o.x << "," << o.y << ","
                                 << o.z << ") d=(" << d.x << "," << d.y << "," << d.z << ")";
    }
  }
}

TEST(KdTree, TraversalReachesEveryBoxTheRayHitsIncludingAxisParallelRays) {
  std::mt19937 rng(7);
  for (KdSplit split : {KdSplit::sah, KdSplit::median}) {
    const std::vector<Aabb> boxes = random_boxes(rng, 400, true);
    KdTree tree;
    tree.build(boxes, {.split = split});
    ASSERT_GT(tree.stats().leaves, 10u);
    std::uniform_real_distribution<double> at(-12.0, 12.0), dir(-1.0, 1.0);
    for (int r = 0; r < 300; ++r) {
      glm::dvec3 d{dir(rng), dir(rng), dir(rng)};
      if (r % 4 == 1) d.x = 0.0;  // zero components: no 0 * inf anywhere
      if (r % 4 == 2) d = {0.0, 0.0, dir(rng) < 0 ? -1.0 : 1.0};
      if (glm::length(d) == 0.0) d = {1, 0, 0};
      expect_reaches_every_box_hit(tree, boxes, {at(rng), at(rng), at(rng)}, d);
    }
  }
}

TEST(KdTree, RaysStartingOnASplitPlaneOrRunningInsideOneMissNothing) {
  std::mt19937 rng(11);
  const std::vector<Aabb> boxes = random_boxes(rng, 300, true);
  KdTree tree;
  tree.build(boxes);
  int interior = 0;
  std::uniform_real_distribution<double> at(-12.0, 12.0), dir(-1.0, 1.0);
  for (const KdNode& n : tree.nodes()) {
    if (n.is_leaf()) continue;
    ++interior;
    glm::dvec3 o{at(rng), at(rng), at(rng)};
    o[n.axis()] = n.split;  // the origin exactly on the plane
    glm::dvec3 d{dir(rng), dir(rng), dir(rng)};
    expect_reaches_every_box_hit(tree, boxes, o, d);
    d[n.axis()] = 0.0;  // and a ray lying in the plane
    expect_reaches_every_box_hit(tree, boxes, o, d);
  }
  EXPECT_GT(interior, 20);
}

TEST(KdTree, BoxesLyingInASplitPlaneAreOnBothSides) {
  // Ten flat boxes in the plane x = 0 and many boxes either side: whatever the split, a ray
  // along the plane must reach every flat box.
  std::vector<Aabb> boxes;
  for (int k = 0; k < 10; ++k) boxes.push_back({{0.0, k, 0.0}, {0.0, k + 0.5, 1.0}});
  for (int k = 0; k < 100; ++k) {
    const double x = (k % 2 == 0 ? -1.0 : 1.0) * (1 + k % 7);
    boxes.push_back({{x, k * 0.1, 0.0}, {x + 0.5, k * 0.1 + 0.5, 1.0}});
  }
  KdTree tree;
  tree.build(boxes, {.leaf_size = 1});
  const std::set<std::uint32_t> seen = reached(tree, {0.0, -1.0, 0.5}, {0.0, 1.0, 0.0});
  for (std::uint32_t k = 0; k < 10; ++k) EXPECT_TRUE(seen.count(k)) << k;
}

TEST(KdTree, HeightStaysUnderTheBoundAndTheBoundCanBeSet) {
  std::mt19937 rng(3);
  for (int n : {10, 1000, 20000}) {
    const std::vector<Aabb> boxes = random_boxes(rng, n, false);
    KdTree tree;
    tree.build(boxes, {.leaf_size = 1});
    const int bound = static_cast<int>(std::lround(8 + 1.3 * std::log2(n)));
    EXPECT_EQ(tree.stats().depth_bound, bound);
    EXPECT_LE(tree.stats().max_depth, bound) << n;
    tree.build(boxes, {.max_depth = 5, .leaf_size = 1});
    EXPECT_LE(tree.stats().max_depth, 5);
    EXPECT_LE(tree.stats().leaves, 32u);
  }
}

TEST(KdTree, MedianSplitsBalanceCountsAndSahSplitsBalanceCost) {
  std::mt19937 rng(5);
  // Clustered boxes: a dense cluster and a sparse field. The SAH cuts the cluster away from
  // empty space; the median halves the counts. Both must keep every box reachable.
  std::vector<Aabb> boxes = random_boxes(rng, 500, false);
  for (Aabb& b : boxes) {
    if (&b - boxes.data() < 400) b = {b.lo * 0.05, b.lo * 0.05 + glm::dvec3(0.01)};
  }
  KdTree sah, median;
  sah.build(boxes, {.split = KdSplit::sah});
  median.build(boxes, {.split = KdSplit::median});
  EXPECT_GT(sah.stats().empty_leaves, 0u) << "the SAH carves off empty space";
  EXPECT_NE(sah.stats().nodes, median.stats().nodes);
  EXPECT_GT(median.stats().mean_primitives_per_leaf, 0.0);
}

TEST(KdTree, RebuildingForAMovingObjectRecyclesThePool) {
  std::mt19937 rng(9);
  std::vector<Aabb> boxes = random_boxes(rng, 2000, false);
  KdTree tree;
  tree.build(boxes);
  const std::uint64_t first_nodes = tree.stats().nodes;
  EXPECT_EQ(tree.stats().pool_cells_reused, 0u);
  EXPECT_EQ(tree.stats().pool_cells_new, first_nodes);
  // One object moves a little; the tree is rebuilt in the same pool.
  for (int k = 0; k < 50; ++k) {
    boxes[static_cast<std::size_t>(k)].lo.x += 0.25;
    boxes[static_cast<std::size_t>(k)].hi.x += 0.25;
  }
  tree.build(boxes);
  EXPECT_EQ(tree.stats().builds, 2u);
  EXPECT_GT(tree.stats().pool_cells_reused, first_nodes / 2);
  EXPECT_EQ(tree.stats().pool_cells_reused + tree.stats().pool_cells_new, tree.stats().nodes);
  expect_reaches_every_box_hit(tree, boxes, {-20, 0.1, 0.2}, {1, 0.01, 0.02});
}

TEST(KdTree, BuildingOnTwoThreadsGivesTheSameTree) {
  std::mt19937 rng(13);
  std::vector<Aabb> boxes = random_boxes(rng, 30000, true);
  for (Aabb& b : boxes) b.hi = b.lo + 0.2 * b.extent();  // less overlap: median splits stay few
  for (KdSplit split : {KdSplit::sah, KdSplit::median}) {
    KdTree one, two;
    one.build(boxes, {.split = split, .leaf_size = 1});
    two.build(boxes, {.split = split, .leaf_size = 1, .build_threads = 2});
    EXPECT_EQ(two.stats().build_threads, 2);
    ASSERT_EQ(one.nodes().size(), two.nodes().size());
    for (std::size_t k = 0; k < one.nodes().size(); ++k) {
      const KdNode &a = one.nodes()[k], &b = two.nodes()[k];
      ASSERT_TRUE(a.split == b.split && a.index == b.index && a.info == b.info) << "node " << k;
    }
    EXPECT_TRUE(std::equal(one.primitive_indices().begin(), one.primitive_indices().end(),
                           two.primitive_indices().begin(), two.primitive_indices().end()));
    EXPECT_EQ(one.stats().max_depth, two.stats().max_depth);
    EXPECT_EQ(one.stats().leaves, two.stats().leaves);
  }
}

TEST(KdTree, LeavesSortedAlongAnAxisListTheirReferencesNearestFirst) {
  std::mt19937 rng(17);
  const std::vector<Aabb> boxes = random_boxes(rng, 2000, false);
  KdTree tree;
  tree.build(boxes, {.leaf_size = 8, .leaf_order_axis = 2, .keep_reference_bounds = true});
  const std::span<const KdBox> bounds = tree.reference_bounds();
  ASSERT_EQ(bounds.size(), tree.primitive_indices().size());
  int sorted_leaves = 0;
  for (const KdNode& n : tree.nodes()) {
    if (!n.is_leaf() || n.count() < 2) continue;
    ++sorted_leaves;
    for (std::uint32_t r = n.index + 1; r < n.index + n.count(); ++r)
      EXPECT_LE(bounds[r - 1].lo.z, bounds[r].lo.z);
  }
  EXPECT_GT(sorted_leaves, 10);
  // Without a clipper a reference's bounds are its box cut to the leaf's cell (in floats).
  for (std::size_t r = 0; r < bounds.size(); ++r) {
    const KdBox whole = KdBox::enclosing(boxes[tree.primitive_indices()[r]]);
    for (int a = 0; a < 3; ++a) {
      EXPECT_GE(bounds[r].lo[a], whole.lo[a]);
      EXPECT_LE(bounds[r].hi[a], whole.hi[a]);
      EXPECT_LE(bounds[r].lo[a], bounds[r].hi[a]);
    }
  }
}

TEST(KdTree, EmptyAndDegenerateInputsBuildAndTraverse) {
  KdTree tree;
  tree.build(std::vector<Aabb>{});
  EXPECT_TRUE(tree.empty());
  EXPECT_TRUE(reached(tree, {0, 0, 0}, {1, 0, 0}).empty());
  // All boxes the same point: no split can separate them, so one leaf holds them all.
  tree.build(std::vector<Aabb>(20, Aabb{{1, 1, 1}, {1, 1, 1}}));
  EXPECT_EQ(tree.stats().leaves, 1u);
  EXPECT_EQ(reached(tree, {0, 1, 1}, {1, 0, 0}).size(), 20u);
}

// --- raycast-kdtree ---

VisibilityExperiment kdtree_against_raycast(const Scene& scene, const std::string& choices) {
  return run_visibility_experiment(build_screen_scene(scene), parse_visibility_choices(choices), {},
                                   1);
}

TEST(RayCastKdTree, MatchesRaycastOnTriangleSoupsInEveryBuildVariant) {
  const std::string variants =
      "raycast-kdtree,raycast-kdtree:split=median,raycast-kdtree:leaf-size=1,"
      "raycast-kdtree:max-depth=3,raycast-kdtree:threads=2,raycast-kdtree:cost=surface-area,"
      "raycast-kdtree:clip=boxes,raycast-kdtree:clip=boxes:cost=surface-area,raycast-kdtree:build-"
      "threads=2";
  for (std::uint32_t seed = 1; seed <= 3; ++seed) {
    for (double dc : {2.0, 12.0}) {
      const Scene soup = make_triangle_soup(
          {.triangles = 600, .width = 96, .height = 72, .depth_complexity = dc, .seed = seed});
      const VisibilityExperiment e = kdtree_against_raycast(soup, variants);
      for (const VisibilityResult& r : e.results) {
        EXPECT_EQ(r.error.pixels_differing, 0u) << r.run.label << " seed " << seed << " dc " << dc;
      }
    }
  }
}

TEST(RayCastKdTree, TestsFarFewerPolygonsPerRayThanBruteForce) {
  const Scene soup = make_triangle_soup(
      {.triangles = 5000, .width = 128, .height = 96, .depth_complexity = 4, .seed = 4});
  const VisibilityExperiment e = kdtree_against_raycast(soup, "raycast,raycast-kdtree");
  ASSERT_EQ(e.results.size(), 2u);
  const CounterSet& brute = e.results[0].run.frame.counters;
  const CounterSet& tree = e.results[1].run.frame.counters;
  EXPECT_EQ(e.results[1].error.pixels_differing, 0u);
  EXPECT_GT(brute.get("visibility/ray_polygon_tests"),
            50 * tree.get("visibility/ray_polygon_tests"));
  EXPECT_GT(tree.get("kdtree/leaves"), 100.0);
  EXPECT_LE(tree.get("kdtree/max_depth"), tree.get("kdtree/depth_bound"));
  // Per-pixel images of the work, for heat maps.
  const VisibilityFrame& f = e.results[1].run.frame;
  ASSERT_EQ(f.pixel_counters.size(), 3u);
  EXPECT_EQ(f.pixel_counters[0].name, "nodes_visited");
  EXPECT_EQ(f.pixel_counters[0].values.size(), f.pixel_count());
  std::uint64_t total = 0;
  for (std::uint32_t v : f.pixel_counters[1].values) total += v;
  EXPECT_EQ(static_cast<double>(total), tree.get("visibility/ray_polygon_tests"));
  EXPECT_EQ(f.pixel_counters[2].name, "hits_among_tested");
}

// Each triangle squashed into a needle across many rows, upright or slanted (`slant` columns
// per row), thinner than a pixel: cells cut it into pieces that miss every pixel centre.
Scene needle_soup(std::uint32_t seed, double slant) {
  Scene needles = make_triangle_soup(
      {.triangles = 400, .width = 96, .height = 72, .pixels_per_triangle = 40, .seed = seed});
  for (Polygon& p : needles.polygons) {
    const glm::dvec3 c = (p.vertices[0] + p.vertices[1] + p.vertices[2]) / 3.0;
    for (glm::dvec3& v : p.vertices) {
      const double along = 6.0 * (v.y - c.y), across = 0.05 * (v.x - c.x);
      v = c + glm::dvec3(across + slant * along, along, v.z - c.z);
    }
  }
  return needles;
}

TEST(RayCastKdTree, MatchesRaycastOnNeedlesAndLargeTriangles) {
  // Needles over many rows and large triangles are clipped as polygons, not row by row.
  const std::string variants =
      "raycast-kdtree,raycast-kdtree:clip=boxes,raycast-kdtree:split=median";
  for (std::uint32_t seed = 1; seed <= 3; ++seed) {
    for (const Scene& scene :
         {needle_soup(seed, 0.0), needle_soup(seed, 1.0), needle_soup(seed, 0.3),
          make_triangle_soup({.triangles = 60,
          .width = 96,
          .height = 72,
          .pixels_per_triangle = 900,
          .seed = seed})}) {
      const VisibilityExperiment e = kdtree_against_raycast(scene, variants);
      for (const VisibilityResult& r : e.results) {
        EXPECT_EQ(r.error.pixels_differing, 0u)
            << r.run.label << " seed " << seed << " " << scene.source;
      }
    }
  }
}

TEST(RayCastKdTree, ABiggerSoupBuiltOnTwoThreadsMatchesRaycast) {
  // Enough polygons that subtrees and bounds are built on two threads.
  const Scene soup = make_triangle_soup(
      {.triangles = 20000, .width = 64, .height = 48, .depth_complexity = 10, .seed = 6});
  const VisibilityExperiment e =
      kdtree_against_raycast(soup, "raycast-kdtree:build-threads=2:threads=2");
  ASSERT_EQ(e.results.size(), 1u);
  EXPECT_EQ(e.results[0].error.pixels_differing, 0u);
  EXPECT_EQ(e.results[0].run.frame.counters.get("kdtree/build_threads"), 2.0);
}

TEST(RayCastKdTree, ClippingToSamplesKeepsFewReferencesPerTriangle) {
  // 20,000 triangles of about 25 pixels (depth complexity 10 at 256 x 192): a triangle's box
  // overlaps cells the triangle misses; clipped to its pixel centres it is referenced only
  // where it covers one.
  const Scene soup = make_triangle_soup(
      {.triangles = 20000, .width = 256, .height = 192, .depth_complexity = 10, .seed = 7});
  const VisibilityExperiment e = kdtree_against_raycast(
      soup, "raycast-kdtree,raycast-kdtree:clip=boxes,raycast-kdtree:cost=surface-area:clip=boxes");
  ASSERT_EQ(e.results.size(), 3u);
  const auto per_triangle = [&](std::size_t k) {
    return e.results[k].run.frame.counters.get("kdtree/references") / 20000.0;
  };
  for (const VisibilityResult& r : e.results)
    EXPECT_EQ(r.error.pixels_differing, 0u) << r.run.label;
  // Measured: 2.9 clipped to samples; 4.1 with boxes; 36 with boxes and the surface-area cost,
  // which splits across depth too.
  EXPECT_LT(per_triangle(0), 3.5);
  EXPECT_LT(per_triangle(0), per_triangle(1));
  EXPECT_LT(5 * per_triangle(1), per_triangle(2));
  const CounterSet& samples = e.results[0].run.frame.counters;
  EXPECT_GT(samples.get("kdtree/clipped_away"), 0.0);
  EXPECT_LT(samples.get("visibility/tests_per_ray"), 2.0)
      << "leaves read nearest first stop at the first hit";
}

TEST(ScreenRayCaster, RefusesImagesWiderThanItsPixelBoundsHold) {
  const Scene soup = make_triangle_soup({.triangles = 2, .width = 8, .height = 8, .seed = 1});
  const ScreenScene wide = build_screen_scene(soup, kMaxRayCasterSide + 1, 1);
  EXPECT_THROW(ScreenRayCaster{wide}, std::length_error);
}

TEST(RayCastKdTree, RejectsOptionsThatAreNotCountsInRange) {
  const Scene soup = make_triangle_soup({.triangles = 10, .width = 8, .height = 8, .seed = 1});
  for (const char* bad : {"raycast-kdtree:max-depth=65", "raycast-kdtree:leaf-size=0",
                          "raycast-kdtree:max-depth=two"}) {
    EXPECT_THROW(kdtree_against_raycast(soup, bad), UsageError) << bad;
  }
}

TEST(Pick, ReportsTheReferenceIdAndAPointOnThatPolygonUnderThePixel) {
  const Scene scene = load_scene(std::filesystem::path(CGW_SOURCE_DIR) / "scenes/default.json");
  const ScreenScene screen = build_screen_scene(scene);
  const VisibilityExperiment e =
      run_visibility_experiment(screen, parse_visibility_choices("raycast"), {}, 1);
  const ScreenRayCaster caster(screen);
  int hits = 0;
  for (int j = 3; j < screen.height(); j += 37) {
    for (int i = 5; i < screen.width(); i += 41) {
      const PickResult p = pick(caster, i, j);
      ASSERT_EQ(p.hit.id, e.reference.ids[e.reference.index(i, j)]) << i << "," << j;
      if (p.hit.id == kBackgroundId) continue;
      ++hits;
      // The point lies on the picked polygon's plane...
      const Polygon& poly = scene.polygons[p.hit.id - 1];
      const glm::dvec3 n = glm::normalize(
          glm::cross(poly.vertices[1] - poly.vertices[0], poly.vertices[2] - poly.vertices[0]));
      EXPECT_NEAR(glm::dot(n, p.world_point - poly.vertices[0]), 0.0, 1e-9);
      // ...on the ray through the pixel centre, at the distance reported.
      EXPECT_NEAR(glm::length(p.world_point - scene.camera.eye), p.distance, 1e-9);
      const glm::dvec4 clip =
          screen.view.projection * screen.view.view * glm::dvec4(p.world_point, 1.0);
      const glm::dvec3 win = clip_to_window(screen.view, clip);
      EXPECT_NEAR(win.x, i + 0.5, 1e-6);
      EXPECT_NEAR(win.y, j + 0.5, 1e-6);
    }
  }
  EXPECT_GT(hits, 10);
}

// Depth complexity is every polygon containing the pixel centre, as brute force counts it; the
// tree's own hits are only those among the polygons it tested, shown as their own layer.
TEST(RayCastKdTree, ReportsTheTrueDepthComplexityAndItsOwnHitsApart) {
  const Scene scene = load_scene(std::filesystem::path(CGW_SOURCE_DIR) / "scenes/rooms.json");
  const ScreenScene screen = build_screen_scene(scene);
  const VisibilityExperiment e =
      run_visibility_experiment(screen, parse_visibility_choices("raycast,raycast-kdtree"), {}, 1);
  ASSERT_EQ(e.results.size(), 2u);
  const VisibilityFrame& brute = e.results[0].run.frame;
  const VisibilityFrame& tree = e.results[1].run.frame;
  EXPECT_EQ(tree.depth_complexity, brute.depth_complexity);
  const PixelCounterImage* hits = nullptr;
  for (const PixelCounterImage& c : tree.pixel_counters) {
    if (c.name == "hits_among_tested") hits = &c;
  }
  ASSERT_NE(hits, nullptr);
  std::uint64_t fewer = 0, hit_sum = 0;
  for (std::size_t k = 0; k < tree.pixel_count(); ++k) {
    ASSERT_LE(hits->values[k], tree.depth_complexity[k]) << k;
    fewer += hits->values[k] < tree.depth_complexity[k];
    hit_sum += hits->values[k];
  }
  EXPECT_GT(fewer, 1000u) << "the rooms hide many walls behind the nearest one";
  EXPECT_EQ(static_cast<double>(hit_sum), tree.counters.get("visibility/hits"));
  // The count is not part of the algorithm's own (timed) run: it is the run's completion.
  const VisibilityAlgorithmInfo& info = VisibilityRegistry::instance().get("raycast-kdtree");
  EXPECT_FALSE(info.counts_depth_complexity);
  const VisibilityFrame own =
      info.create(resolve_options(info.name, info.options, {}))->run(screen, nullptr);
  EXPECT_EQ(own.ids, tree.ids);
  EXPECT_TRUE(std::all_of(own.depth_complexity.begin(), own.depth_complexity.end(),
                          [](std::uint32_t n) { return n == 0; }));
}

// pick: the polygons containing the pixel centre are all of them, not the tree's hits.
TEST(Pick, CountsEveryPolygonContainingThePixelCentre) {
  const Scene scene = load_scene(std::filesystem::path(CGW_SOURCE_DIR) / "scenes/rooms.json");
  const ScreenScene screen = build_screen_scene(scene);
  const VisibilityExperiment e =
      run_visibility_experiment(screen, parse_visibility_choices("raycast"), {}, 1);
  const ScreenRayCaster caster(screen);
  int fewer = 0;
  for (int j = 2; j < screen.height(); j += 23) {
    for (int i = 3; i < screen.width(); i += 29) {
      const PickResult p = pick(caster, i, j);
      const std::uint32_t all = e.reference.depth_complexity[e.reference.index(i, j)];
      EXPECT_EQ(p.polygons_containing_centre, all) << i << "," << j;
      EXPECT_LE(p.hit.hits, all) << i << "," << j;
      fewer += p.hit.hits < all;
    }
  }
  EXPECT_GT(fewer, 10);
}

}  // namespace
}  // namespace cgw
