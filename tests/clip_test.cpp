// Clipping in homogeneous coordinates and the view pipeline around it.
#include "pipeline/clip.h"

#include <gtest/gtest.h>

#include "pipeline/screen_scene.h"
#include "test_scenes.h"
#include "visibility/registry.h"
#include "visibility/run.h"

namespace cgw {
namespace {

TEST(Clip, PolygonInsideTheViewVolumeIsUntouched) {
  std::vector<glm::dvec4> p{{0, 0, 0, 1}, {0.5, 0, 0, 1}, {0, 0.5, 0, 1}};
  const auto before = p;
  EXPECT_EQ(clip_polygon(p), ClipOutcome::inside);
  EXPECT_EQ(p, before);
}

TEST(Clip, PolygonWhollyOutsideIsRemoved) {
  std::vector<glm::dvec4> p{{2, 0, 0, 1}, {3, 0, 0, 1}, {2, 1, 0, 1}};
  EXPECT_EQ(clip_polygon(p), ClipOutcome::outside);
  EXPECT_TRUE(p.empty());
}

TEST(Clip, VertexBehindTheEyeIsCutAtTheNearPlaneBeforeTheDivide) {
  // One vertex has w < 0 (behind the eye): dividing first would fling it to the wrong side.
  std::vector<glm::dvec4> p{{0, 0, 0.5, 1}, {0.2, 0, 0.5, 1}, {0, 0, 0.5, -1}};
  EXPECT_EQ(clip_polygon(p), ClipOutcome::clipped);
  ASSERT_GE(p.size(), 3u);
  for (const glm::dvec4& v : p) {
    EXPECT_GT(v.w, 0.0);
    EXPECT_GE(v.z + v.w, -1e-12) << "inside the near plane";
  }
}

TEST(Clip, SharedEdgeIsCutAtTheSamePointFromBothSides) {
  const glm::dvec4 a{-0.3, -0.2, 0.1, 1}, b{1.7, 0.4, -0.3, 1};
  std::vector<glm::dvec4> left{a, b, {-0.5, 0.6, 0.0, 1}};
  std::vector<glm::dvec4> right{b, a, {0.4, -0.9, 0.0, 1}};  // walks the edge the other way
  clip_polygon(left);
  clip_polygon(right);
  int shared = 0;
  for (const auto& u : left)
    for (const auto& v : right) shared += u == v;
  EXPECT_GE(shared, 2) << "the cut point on the x = w plane and vertex a must match bit for bit";
}

TEST(ViewPipeline, PolygonCrossingTheNearPlaneKeepsItsIdAndIsCounted) {
  Scene s;
  s.image = {64, 48, {}};
  s.camera.eye = {0, 1, 0};
  s.camera.target = {0, 1, -1};
  s.camera.near = 0.5;
  Polygon floor;
  floor.id = 1;
  floor.vertices = {{-5, 0, 5}, {5, 0, 5}, {5, 0, -20}, {-5, 0, -20}};  // runs behind the eye
  s.polygons.push_back(floor);
  const ScreenScene screen = build_screen_scene(s);
  ASSERT_EQ(screen.polygons.size(), 1u);
  EXPECT_EQ(screen.polygons[0].id, 1u);
  EXPECT_TRUE(screen.polygons[0].clipped);
  EXPECT_EQ(screen.counts.polygons_clipped, 1u);
  const VisibilityRun run =
      run_visibility(VisibilityRegistry::instance().get("zbuffer"), {}, screen);
  // The floor fills the lower half of the image up to the horizon and nothing above it.
  EXPECT_EQ(run.frame.ids[run.frame.index(32, 47)], 1u);
  EXPECT_EQ(run.frame.ids[run.frame.index(32, 5)], kBackgroundId);
}

TEST(ViewPipeline, DepthPlaneMatchesTheProjectedVerticesDepth) {
  Scene s;
  s.image = {80, 60, {}};
  Polygon p;
  p.id = 1;
  p.vertices = {{-1, -1, -1}, {1, -0.5, 0.5}, {0.2, 1, -2}};
  s.polygons.push_back(p);
  const ScreenScene screen = build_screen_scene(s);
  ASSERT_EQ(screen.polygons.size(), 1u);
  for (const glm::dvec3& w : screen.polygons[0].window) {
    EXPECT_NEAR(screen.polygons[0].depth.at(w.x, w.y), w.z, 1e-12);
  }
}

TEST(ViewPipeline, EdgeOnPolygonIsCountedAsDegenerate) {
  Scene s = test::pixel_scene(10, 10);
  Polygon p;
  p.id = 1;
  p.vertices = {{2, 2, 0}, {7, 2, 0}, {7, 2, -5}};  // contains the view direction
  s.polygons.push_back(p);
  const ScreenScene screen = build_screen_scene(s);
  EXPECT_TRUE(screen.polygons.empty());
  EXPECT_EQ(screen.counts.polygons_degenerate, 1u);
}

TEST(ViewPipeline, APolygonWithoutAPlaneIsDegenerateNotDrawn) {
  Scene s;
  s.image = {32, 32, {}};
  Polygon bowtie;  // a figure eight whose two lobes cancel: Newell's normal is zero
  bowtie.id = 1;
  bowtie.vertices = {{-1, -1, 0}, {1, 1, 0}, {1, -1, 0}, {-1, 1, 0}};
  s.polygons.push_back(bowtie);
  const ScreenScene screen = build_screen_scene(s);
  EXPECT_TRUE(screen.polygons.empty());
  EXPECT_EQ(screen.counts.polygons_degenerate, 1u);
}

}  // namespace
}  // namespace cgw
