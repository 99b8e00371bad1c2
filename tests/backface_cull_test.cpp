// Back-face culling by signed screen area, and the perspective case a view-direction test gets
// wrong.
#include "pipeline/backface_cull.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>

#include "frame/recipe.h"
#include "measure/visibility_experiment.h"
#include "scene/scene_loader.h"
#include "test_scenes.h"

namespace cgw {
namespace {

const std::filesystem::path kScenes = std::filesystem::path(CGW_SOURCE_DIR) / "scenes";

TEST(BackfaceCull, CounterClockwiseAsSeenIsFrontAndClockwiseIsBack) {
  Scene s = test::pixel_scene(10, 10);
  // Window y points down, so listing window points clockwise on the page is counter-clockwise
  // in the world as the viewer (looking down -z, y up) sees it... the pixel scene flips y.
  test::add_window_polygon(s, {{2, 7}, {7, 7}, {7, 2}});  // world: (2,3) (7,3) (7,8): CCW
  test::add_window_polygon(s, {{2, 2}, {7, 2}, {7, 7}});  // world: (2,8) (7,8) (7,3): CW
  ScreenScene screen = build_screen_scene(s);
  ASSERT_EQ(screen.polygons.size(), 2u);
  EXPECT_TRUE(is_front_facing(screen.polygons[0]));
  EXPECT_FALSE(is_front_facing(screen.polygons[1]));
  EXPECT_EQ(cull_back_faces(screen), 1u);
  ASSERT_EQ(screen.polygons.size(), 1u);
  EXPECT_EQ(screen.polygons[0].id, 1u);
}

TEST(BackfaceCull, KeepsAPanelFacingTheEyeThatAViewDirectionTestWouldCull) {
  const Scene scene = load_scene(kScenes / "backface_perspective.json");
  const Polygon& panel = scene.polygons[0];
  const glm::dvec3 normal = glm::normalize(
      glm::cross(panel.vertices[1] - panel.vertices[0], panel.vertices[2] - panel.vertices[0]));
  const glm::dvec3 forward = glm::normalize(scene.camera.target - scene.camera.eye);
  ASSERT_GT(glm::dot(normal, forward), 0.0) << "the naive test calls this panel a back face";
  ASSERT_LT(glm::dot(normal, panel.vertices[0] - scene.camera.eye), 0.0) << "but it faces the eye";

  const auto choices = parse_visibility_choices("zbuffer,zbuffer:cull=back");
  const VisibilityExperiment e =
      run_visibility_experiment(build_screen_scene(scene), choices, {}, 1);
  const VisibilityFrame& plain = e.results[0].run.frame;
  const VisibilityFrame& culled = e.results[1].run.frame;
  const auto count = [](const VisibilityFrame& f, PolygonId id) {
    return std::count(f.ids.begin(), f.ids.end(), id);
  };
  EXPECT_GT(count(plain, 1), 100);
  EXPECT_EQ(count(culled, 1), count(plain, 1)) << "the panel facing the eye is kept";
  EXPECT_GT(count(plain, 2), 100);
  EXPECT_EQ(count(culled, 2), 0) << "the panel seen from behind is culled";
  // The back panel and the icosahedron's faces turned away: under perspective, from close by,
  // more than half of a convex solid's faces turn away (13 of 21 here).
  EXPECT_EQ(e.results[1].run.frame.counters.get("visibility/polygons_culled_back"), 13.0);
}

TEST(BackfaceCull, LeavesTheImageOfAClosedSolidUnchangedAndHalvesItsFragments) {
  const Scene scene = load_scene(kScenes / "backface_perspective.json");
  const auto choices = parse_visibility_choices("zbuffer,zbuffer:cull=back");
  const VisibilityExperiment e =
      run_visibility_experiment(build_screen_scene(scene), choices, {}, 1);
  const VisibilityFrame& plain = e.results[0].run.frame;
  const VisibilityFrame& culled = e.results[1].run.frame;
  std::size_t mesh_pixels = 0;
  for (std::size_t k = 0; k < plain.ids.size(); ++k) {
    if (plain.ids[k] > 2) {  // the icosahedron's faces
      ++mesh_pixels;
      EXPECT_EQ(culled.ids[k], plain.ids[k]);
    }
  }
  EXPECT_GT(mesh_pixels, 1000u);
  // Every pixel of the solid had a front and a back face behind it; now only the front one.
  EXPECT_EQ(culled.counters.get("visibility/depth_complexity"), 1.0);
  EXPECT_GT(plain.counters.get("visibility/depth_complexity"), 1.4);
}

// Culling is the stage ahead of visibility, not an option repeated on every algorithm; the
// choice "NAME:cull=back" still writes it, and any algorithm can be culled.
TEST(BackfaceCull, IsAStageAheadOfEveryVisibilityAlgorithmNotAnOptionOfIt) {
  const Scene scene = load_scene(std::filesystem::path(CGW_SOURCE_DIR) / "scenes" / "default.json");
  const ScreenScene screen = build_screen_scene(scene);
  for (const VisibilityAlgorithmInfo& info : VisibilityRegistry::instance().all()) {
    const bool has = std::any_of(info.options.begin(), info.options.end(),
                                 [](const OptionSpec& o) { return o.name == "cull"; });
    EXPECT_FALSE(has) << info.name;
    if (info.independent_peer) continue;
    const VisibilityRun run = run_visibility(info, {}, screen, 1, nullptr, "back");
    EXPECT_EQ(run.cull, "back");
    EXPECT_EQ(run.options.count("cull"), 0u);
  }
  const std::vector<VisibilityChoice> written = parse_visibility_choices("painter:cull=back");
  ASSERT_EQ(written.size(), 1u);
  EXPECT_EQ(written[0].cull, "back");
  EXPECT_EQ(written[0].label, "painter:cull=back");
  EXPECT_TRUE(written[0].options.empty());
  Recipe r;
  r.set(Stage::visibility, "zbuffer:cull=back");
  EXPECT_EQ(r.cull, "back");
  EXPECT_THROW(r.set(Stage::visibility, "zbuffer:cull=sideways"), UsageError);
}

}  // namespace
}  // namespace cgw
