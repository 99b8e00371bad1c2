// Potentially visible sets. From-region: the cells and portals of a scene file, the stabbing-
// line test through portal sequences, and the rooms scene's sets checked to be supersets of
// what ray casting sees from many viewpoints in each cell. From-point: the occlusion walk's set
// contains every polygon seen at a pixel centre. Culling with either never changes the picture.
#include <gtest/gtest.h>

#include <algorithm>

#include "accel/point_pvs.h"
#include "accel/region_pvs.h"
#include "accel/visible_from.h"
#include "measure/triangle_soup.h"
#include "measure/visibility_experiment.h"
#include "scene/scene_loader.h"

namespace cgw {
namespace {

const std::filesystem::path kScenes = std::filesystem::path(CGW_SOURCE_DIR) / "scenes";

SceneError parse_failure(const std::string& text) {
  try {
    parse_scene(text, "cells.json", std::filesystem::temp_directory_path());
  } catch (const SceneError& e) {
    return e;
  }
  ADD_FAILURE() << "no error for " << text;
  return SceneError("", "", "");
}

constexpr const char* kTwoCells =
    R"("cells": [{"name": "a", "min": [0, 0, 0], "max": [4, 3, 4]},
                 {"name": "b", "min": [4, 0, 0], "max": [8, 3, 4]}])";

TEST(SceneCells, ReadsCellsAndPortalsWhicheverComesFirst) {
  const Scene s = parse_scene(
      std::string(
          R"({"portals": [{"between": ["a", "b"], "min": [4, 0, 1], "max": [4, 2, 2]}], )") +
          kTwoCells + "}",
      "cells.json", std::filesystem::temp_directory_path());
  ASSERT_EQ(s.cells.size(), 2u);
  ASSERT_EQ(s.portals.size(), 1u);
  EXPECT_EQ(s.cells[1].name, "b");
  EXPECT_EQ(s.portals[0].from, 0u);
  EXPECT_EQ(s.portals[0].to, 1u);
}

TEST(SceneCells, BadCellsAndPortalsAreErrorsThatNameThePlace) {
  const std::string cells = kTwoCells;
  struct Case {
    std::string text, location, words;
  };
  const std::vector<Case> cases = {
      {R"({"cells": [{"name": "a", "min": [0, 0, 0], "max": [0, 3, 4]}]})", "cells[0]", "below"},
      {R"({"cells": [{"name": "a", "min": [0, 0, 0], "max": [4, 3, 4]}, {"name": "b", "min": [2, 0, 0], "max": [6, 3, 4]}]})",
       "cells[1]", "overlaps cell \"a\""},
      {"{" + cells +
           R"(, "portals": [{"between": ["a", "c"], "min": [4, 0, 1], "max": [4, 2, 2]}]})",
       "portals[0].between[1]", "no cell is named \"c\""},
      {"{" + cells +
           R"(, "portals": [{"between": ["a", "b"], "min": [3, 0, 1], "max": [3, 2, 2]}]})",
       "portals[0]", "in the wall"},
      {"{" + cells +
           R"(, "portals": [{"between": ["a", "b"], "min": [4, 0, 3], "max": [4, 2, 5]}]})",
       "portals[0]", "within both cells"},
      {"{" + cells +
           R"(, "portals": [{"between": ["a", "a"], "min": [4, 0, 1], "max": [4, 2, 2]}]})",
       "portals[0].between", "two different cells"},
  };
  for (const Case& c : cases) {
    const SceneError e = parse_failure(c.text);
    EXPECT_EQ(e.location(), c.location) << e.what();
    EXPECT_NE(e.message().find(c.words), std::string::npos) << e.what();
  }
}

// Four rooms around a square: A -> B -> C -> D, with doors such that the path turns back on
// itself (east, north, then west): no straight line passes all three doors.
Scene four_rooms_in_a_ring(bool add_door_a_d) {
  Scene s;
  s.source = "ring";
  s.cells = {{"A", {0, 0, 0}, {4, 3, 4}, {}, {}},
             {"B", {4, 0, 0}, {8, 3, 4}, {}, {}},
             {"C", {4, 0, 4}, {8, 3, 8}, {}, {}},
             {"D", {0, 0, 4}, {4, 3, 8}, {}, {}}};
  s.portals = {{0, 1, {4, 0, 1}, {4, 2, 2}, "p0"},
               {1, 2, {5, 0, 4}, {6, 2, 4}, "p1"},
               {2, 3, {4, 0, 5}, {4, 2, 6}, "p2"}};
  if (add_door_a_d) s.portals.push_back({0, 3, {1, 0, 4}, {2, 2, 4}, "p3"});
  // One floor polygon per room, so the sets have polygons to hold.
  for (const Cell& c : s.cells) {
    Polygon p;
    p.id = static_cast<PolygonId>(s.polygons.size() + 1);
    p.vertices = {{c.lo.x + 0.5, 0, c.lo.z + 0.5},
                  {c.lo.x + 0.5, 0, c.hi.z - 0.5},
                  {c.hi.x - 0.5, 0, c.hi.z - 0.5},
                  {c.hi.x - 0.5, 0, c.lo.z + 0.5}};
    s.polygons.push_back(p);
  }
  return s;
}

TEST(RegionPvs, ACellIsVisibleOnlyThroughPortalsOneLineCanPass) {
  Scene s = four_rooms_in_a_ring(false);
  const RegionPvsStats stats = precompute_region_pvs(s);
  EXPECT_EQ(s.cells[0].pvs_cells, (std::vector<std::size_t>{0, 1, 2})) << "D hides behind the turn";
  EXPECT_EQ(s.cells[0].pvs_polygons, (std::vector<PolygonId>{1, 2, 3}));
  EXPECT_EQ(s.cells[3].pvs_cells, (std::vector<std::size_t>{1, 2, 3}));
  EXPECT_EQ(s.cells[1].pvs_cells, (std::vector<std::size_t>{0, 1, 2, 3}));
  EXPECT_GT(stats.portal_sequences, 0u);
  EXPECT_GT(stats.stabbing_lines_tried, 0u);
  EXPECT_EQ(stats.depth_limit_hits, 0u);
  // A door from A straight into D makes D visible.
  Scene t = four_rooms_in_a_ring(true);
  precompute_region_pvs(t);
  EXPECT_EQ(t.cells[0].pvs_cells.size(), 4u);
}

TEST(RegionPvs, TheSequenceLimitKeepsEverythingBeyondIt) {
  Scene s = four_rooms_in_a_ring(false);
  const RegionPvsStats stats = precompute_region_pvs(s, {.max_portals = 1});
  EXPECT_GT(stats.depth_limit_hits, 0u);
  EXPECT_EQ(s.cells[0].pvs_cells.size(), 4u) << "cut short, it must keep what it cannot rule out";
}

TEST(RegionPvs, OnTheRoomsSceneEachCellsSetHoldsEverythingSeenFromInsideIt) {
  Scene s = load_scene(kScenes / "rooms.json");
  ASSERT_EQ(s.cells.size(), 12u);
  precompute_region_pvs(s);
  std::size_t smaller = 0;
  for (std::size_t c = 0; c < s.cells.size(); ++c) {
    const std::vector<PolygonId>& pvs = s.cells[c].pvs_polygons;
    const std::set<PolygonId> seen =
        visible_from_cell(s, c, {.face_resolution = 40, .positions_per_axis = 2});
    ASSERT_FALSE(seen.empty());
    for (PolygonId id : seen) {
      EXPECT_TRUE(std::binary_search(pvs.begin(), pvs.end(), id))
          << s.cells[c].name << " sees polygon " << id << " (" << s.polygons[id - 1].name
          << ") that is not in its set";
    }
    EXPECT_GE(pvs.size(), seen.size());
    if (pvs.size() < s.polygons.size()) ++smaller;
  }
  EXPECT_GE(smaller, 8u) << "most rooms see only part of the floor";
}

TEST(PointPvs, HoldsEveryPolygonSeenAtAPixelCentreAndHidesSome) {
  std::vector<ScreenScene> screens;
  std::vector<Scene> scenes = {
      load_scene(kScenes / "rooms.json"), load_scene(kScenes / "default.json"),
      make_triangle_soup(
          {.triangles = 3000, .width = 120, .height = 90, .depth_complexity = 8, .seed = 3})};
  for (const Scene& scene : scenes) {
    const ScreenScene screen = build_screen_scene(scene);
    const PointPvs pvs = compute_point_pvs(screen);
    const VisibilityExperiment e =
        run_visibility_experiment(screen, parse_visibility_choices("raycast"), {}, 1);
    for (PolygonId id : e.reference.ids) {
      if (id == kBackgroundId) continue;
      ASSERT_TRUE(std::binary_search(pvs.polygons.begin(), pvs.polygons.end(), id))
          << scene.source << ": polygon " << id << " is seen but not in the set";
    }
    EXPECT_LT(pvs.polygons.size(), screen.polygons.size()) << scene.source;
    EXPECT_GT(pvs.nodes_occluded + pvs.polygons_occluded, 0u) << scene.source;
  }
}

TEST(PvsCulling, NeverChangesThePictureOfTheRoomsScene) {
  Scene s = load_scene(kScenes / "rooms.json");
  precompute_region_pvs(s);
  const ScreenScene screen = build_screen_scene(s);
  const VisibilityExperiment e = run_visibility_experiment(
      screen,
      parse_visibility_choices(
          "zbuffer:cull=region-pvs,scanline:cull=point-pvs,"
          "painter:cull=frustum+region-pvs,raycast-kdtree:cull=frustum+point-pvs"),
      {}, 1);
  for (const VisibilityResult& r : e.results) {
    EXPECT_EQ(r.error.pixels_differing, 0u) << r.run.label;
    EXPECT_GT(r.run.frame.counters.get("visibility/polygons_culled_pvs"), 0.0) << r.run.label;
  }
  EXPECT_EQ(e.results[0].run.frame.counters.get("visibility/pvs_cell"), 0.0)
      << "the camera is in room_0_0";
}

TEST(PvsCulling, RegionPvsOnASceneWithoutCellsIsAClearError) {
  const Scene s = load_scene(kScenes / "default.json");
  const ScreenScene screen = build_screen_scene(s);
  try {
    run_visibility_experiment(screen, parse_visibility_choices("zbuffer:cull=region-pvs"), {}, 1);
    ADD_FAILURE() << "no error";
  } catch (const UsageError& e) {  // the user's choice of cull for this scene: exit 2
    EXPECT_NE(std::string(e.what()).find("cells and portals"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace cgw
