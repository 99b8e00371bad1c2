// The AABB-frustum test with a positive and a negative vertex per plane, and frustum culling of
// whole objects in the pipeline: it changes the work, never the polygons that come out.
#include "accel/frustum.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <random>

#include "measure/visibility_experiment.h"
#include "pipeline/clip.h"
#include "scene/scene_loader.h"

namespace cgw {
namespace {

ViewTransform looking_down_minus_z() {
  Camera c;  // eye (0, 0, 5) looking at the origin, fovy 45, near 0.1, far 100
  return make_view_transform(c, 400, 400);
}

TEST(Frustum, PositiveAndNegativeVerticesAreTheFurthestCornersAlongAndAgainstTheNormal) {
  const Aabb box{{-1, -2, -3}, {1, 2, 3}};
  EXPECT_EQ(positive_vertex(box, {1, -1, 0.5}), glm::dvec3(1, -2, 3));
  EXPECT_EQ(negative_vertex(box, {1, -1, 0.5}), glm::dvec3(-1, 2, -3));
}

TEST(Frustum, ClassifiesBoxesInsideOutsideAndCrossing) {
  const Frustum f(looking_down_minus_z());
  EXPECT_EQ(f.classify({{-0.5, -0.5, -0.5}, {0.5, 0.5, 0.5}}), FrustumSide::inside);
  EXPECT_EQ(f.classify({{-1, -1, 6}, {1, 1, 7}}), FrustumSide::outside) << "behind the eye";
  EXPECT_EQ(f.classify({{-1, -1, -200}, {1, 1, -150}}), FrustumSide::outside) << "past far";
  EXPECT_EQ(f.classify({{-1, -1, -1}, {100, 1, 1}}), FrustumSide::intersecting);
  EXPECT_EQ(f.classify({{-1000, -1000, -50}, {1000, 1000, -40}}), FrustumSide::intersecting)
      << "a box around the whole frustum crosses its planes";
}

TEST(Frustum, ABoxThatOnlyTouchesAPlaneCountsAsCrossingIt) {
  // The right plane through the eye: x = tan(22.5 deg) * depth. A box whose left face lies in it
  // touches the frustum; a touch is kept (never culled), so it is "intersecting".
  const ViewTransform vt = looking_down_minus_z();
  const Frustum f(vt);
  const double slope = std::tan(glm::radians(22.5));
  const double depth = 5.0;  // the plane z = 0 is 5 in front of the eye
  const double x = slope * depth;
  EXPECT_EQ(f.classify({{x, -0.1, -0.0}, {x + 1, 0.1, 0.0}}), FrustumSide::intersecting);
  EXPECT_EQ(f.classify({{x + 0.01, -0.1, 0.0}, {x + 1, 0.1, 0.0}}), FrustumSide::outside);
  EXPECT_EQ(f.classify({{x - 0.5, -0.1, 0.0}, {x - 0.01, 0.1, 0.0}}), FrustumSide::inside);
}

// Clips each face of `box` against the view volume: inside, clipped or outside, as the
// pipeline would find it.
std::vector<ClipOutcome> clip_faces(const ViewTransform& vt, const Aabb& box) {
  std::vector<ClipOutcome> out;
  for (int axis = 0; axis < 3; ++axis) {
    const int u = (axis + 1) % 3, v = (axis + 2) % 3;
    for (double side : {box.lo[axis], box.hi[axis]}) {
      std::vector<glm::dvec4> clip;
      for (const auto& [a, b] : {std::pair{0, 0}, {1, 0}, {1, 1}, {0, 1}}) {
        glm::dvec3 p;
        p[axis] = side;
        p[u] = a == 0 ? box.lo[u] : box.hi[u];
        p[v] = b == 0 ? box.lo[v] : box.hi[v];
        clip.push_back(vt.projection * vt.view * glm::dvec4(p, 1.0));
      }
      out.push_back(clip_polygon(clip));
    }
  }
  return out;
}

TEST(Frustum, IsExactForOutsideAndInsideAndConservativeOffTheCorners) {
  // A camera turned 45 degrees, so its planes are not aligned with the boxes' axes, and many
  // random boxes. "outside" must mean every face is clipped away and "inside" that no face is
  // cut. Some boxes are outside without being wholly outside any one plane (off a corner of
  // the frustum): the test calls those "intersecting", and clipping then removes them.
  Camera c;
  c.eye = {0, 0, 0};
  c.target = {1, 0.3, -1};
  c.near = 0.5;
  c.far = 30;
  const ViewTransform vt = make_view_transform(c, 300, 200);
  const Frustum f(vt);
  std::mt19937 rng(42);
  std::uniform_real_distribution<double> at(-25.0, 25.0), size(0.1, 8.0);
  FrustumTestCounts counts;
  int off_corner = 0;
  for (int k = 0; k < 20000; ++k) {
    const glm::dvec3 lo{at(rng), at(rng) * 0.4, at(rng)};
    const Aabb box{lo, lo + glm::dvec3{size(rng), size(rng), size(rng)}};
    const FrustumSide side = f.classify(box, &counts);
    const std::vector<ClipOutcome> faces = clip_faces(vt, box);
    const bool all_outside = std::all_of(faces.begin(), faces.end(),
                                         [](ClipOutcome o) { return o == ClipOutcome::outside; });
    const bool none_cut = std::all_of(faces.begin(), faces.end(),
                                      [](ClipOutcome o) { return o == ClipOutcome::inside; });
    if (side == FrustumSide::outside) {
      EXPECT_TRUE(all_outside) << k;
    }
    if (side == FrustumSide::inside) {
      EXPECT_TRUE(none_cut) << k;
    }
    if (side == FrustumSide::intersecting && all_outside) ++off_corner;
  }
  EXPECT_EQ(counts.boxes, 20000u);
  EXPECT_GT(counts.outside, 1000u);
  EXPECT_GT(counts.inside, 50u);
  EXPECT_GT(off_corner, 10) << "conservative cases exist and are kept for clipping";
  // At most 12 distances per box: two vertices for each of six planes.
  EXPECT_LE(counts.plane_tests, 12u * counts.boxes);
}

Scene meshes_around_the_camera() {
  // Five 2-triangle meshes: one in view, one behind the eye, one past far, one off to the side,
  // one crossing the left edge of the view; plus lone polygons in and out of view.
  Scene s;
  s.source = "test";
  s.image.width = 64;
  s.image.height = 48;
  auto quad = [&](glm::dvec3 c, double r, std::uint32_t object) {
    for (int t = 0; t < 2; ++t) {
      Polygon p;
      p.id = static_cast<PolygonId>(s.polygons.size() + 1);
      p.object = object;
      if (t == 0) {
        p.vertices = {c + glm::dvec3(-r, -r, 0), c + glm::dvec3(r, -r, 0), c + glm::dvec3(r, r, 0)};
      } else {
        p.vertices = {c + glm::dvec3(-r, -r, 0), c + glm::dvec3(r, r, 0), c + glm::dvec3(-r, r, 0)};
      }
      s.polygons.push_back(p);
    }
  };
  quad({0, 0, 0}, 0.5, 1);
  quad({0, 0, 8}, 0.5, 2);
  quad({0, 0, -300}, 0.5, 3);
  quad({40, 0, 0}, 0.5, 4);
  quad({-2.5, 0, 0}, 1.0, 5);
  quad({0.3, 0.3, 0.5}, 0.2, 0);
  quad({0, -50, 0}, 0.2, 0);
  return s;
}

void expect_same_polygons(const ScreenScene& a, const ScreenScene& b) {
  ASSERT_EQ(a.polygons.size(), b.polygons.size());
  for (std::size_t k = 0; k < a.polygons.size(); ++k) {
    EXPECT_EQ(a.polygons[k].id, b.polygons[k].id);
    EXPECT_EQ(a.polygons[k].fixed, b.polygons[k].fixed);
    EXPECT_EQ(a.polygons[k].window, b.polygons[k].window);
  }
  EXPECT_EQ(a.counts.polygons_outside, b.counts.polygons_outside);
}

TEST(FrustumCulling, DropsWholeObjectsOutsideAndSkipsClippingInsideWithTheSamePolygonsOut) {
  const Scene s = meshes_around_the_camera();
  const ScreenScene plain = build_screen_scene(s, 64, 48);
  const ScreenScene culled = build_screen_scene(s, 64, 48, {.frustum_cull = true});
  expect_same_polygons(plain, culled);
  EXPECT_EQ(culled.counts.objects_tested, 5u + 4u);  // five meshes, four lone triangles
  EXPECT_EQ(culled.counts.objects_outside, 3u + 2u);
  EXPECT_EQ(culled.counts.polygons_culled_frustum, 6u + 2u);
  EXPECT_EQ(culled.counts.objects_intersecting, 1u);
  EXPECT_EQ(culled.counts.polygons_clip_skipped, 4u);
  EXPECT_EQ(plain.counts.objects_tested, 0u);
}

TEST(FrustumCulling, NeverChangesThePolygonsOfAnyShippedScene) {
  const std::filesystem::path dir = std::filesystem::path(CGW_SOURCE_DIR) / "scenes";
  int scenes = 0;
  for (const auto& entry : std::filesystem::directory_iterator(dir)) {
    if (entry.path().extension() != ".json") continue;
    const Scene s = load_scene(entry.path());
    expect_same_polygons(
        build_screen_scene(s, s.image.width, s.image.height),
        build_screen_scene(s, s.image.width, s.image.height, {.frustum_cull = true}));
    ++scenes;
  }
  EXPECT_GT(scenes, 10);
}

TEST(FrustumCulling, IsAnOptionOfEveryAlgorithmCombinableWithBackFaceCulling) {
  const Scene s = meshes_around_the_camera();
  const ScreenScene screen = build_screen_scene(s, 64, 48);
  const VisibilityExperiment e = run_visibility_experiment(
      screen, parse_visibility_choices("zbuffer:cull=frustum,painter:cull=back+frustum,warnock"),
      {}, 1);
  for (const VisibilityResult& r : e.results)
    EXPECT_EQ(r.error.pixels_differing, 0u) << r.run.label;
  const CounterSet& z = e.results[0].run.frame.counters;
  EXPECT_EQ(z.get("visibility/frustum_objects_outside"), 5.0);
  EXPECT_EQ(z.get("visibility/polygons_culled_frustum"), 8.0);
  EXPECT_GE(z.get("visibility/pipeline_ms"), 0.0);
  EXPECT_FALSE(e.results[2].run.frame.counters.has("visibility/frustum_objects_outside"));
}

// A program error, not the user's: no command builds a screen scene from a temporary.
TEST(FrustumCulling, OfAScreenSceneBuiltFromATemporaryIsAClearError) {
  const ScreenScene screen = build_screen_scene(meshes_around_the_camera());
  EXPECT_EQ(screen.world, nullptr);
  EXPECT_THROW(
      run_visibility_experiment(screen, parse_visibility_choices("zbuffer:cull=frustum"), {}, 1),
      std::logic_error);
}

}  // namespace
}  // namespace cgw
