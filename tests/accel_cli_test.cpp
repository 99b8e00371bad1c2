// The acceleration commands as a user runs them: pick, pvs, render's heat map of kd-tree
// work, and the ray bench.
#include <gtest/gtest.h>

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <string>

#include "scene/scene_loader.h"
#include "visibility/run.h"
#include "workbench_runner.h"

namespace fs = std::filesystem;

namespace {

using cgw::test::Outcome;
Outcome run(const std::string& arguments) { return cgw::test::run_workbench(arguments); }
std::string scene(const std::string& name) { return cgw::test::shipped_scene(name); }

class AccelCli : public cgw::test::WorkbenchTest {};

TEST_F(AccelCli, PickPrintsThePolygonUnderAPixelAsTextOrJson) {
  const Outcome text = run("pick --scene " + scene("default.json") + " --pixel 2,2");
  ASSERT_EQ(text.exit_code, 0) << text.output;
  EXPECT_NE(text.output.find("polygon 1 \"back wall\""), std::string::npos) << text.output;
  const Outcome json = run("pick --scene " + scene("default.json") + " --pixel 2,2 --json");
  ASSERT_EQ(json.exit_code, 0) << json.output;
  const nlohmann::json j = nlohmann::json::parse(json.output);
  EXPECT_EQ(j["id"], 1);
  EXPECT_NEAR(j["point"][2].get<double>(), -4.0, 1e-9) << "on the back wall, z = -4";
  EXPECT_GT(j["distance"].get<double>(), 0.0);
}

// At this pixel of the rooms nine walls contain the centre, and the tree's ray, stopping at the
// nearest, tests only one: pick says both, each for what it is.
TEST_F(AccelCli, PickCountsEveryPolygonContainingThePixelCentreApartFromTheTreesTests) {
  const cgw::Scene rooms = cgw::load_scene(fs::path(CGW_SOURCE_DIR) / "scenes" / "rooms.json");
  const cgw::VisibilityFrame truth =
      cgw::run_visibility(cgw::VisibilityRegistry::instance().get("raycast"), {},
                          cgw::build_screen_scene(rooms))
          .frame;
  const std::uint32_t all = truth.depth_complexity[truth.index(250, 120)];
  const Outcome json = run("pick --scene " + scene("rooms.json") + " --pixel 250,120 --json");
  ASSERT_EQ(json.exit_code, 0) << json.output;
  const nlohmann::json j = nlohmann::json::parse(json.output);
  EXPECT_EQ(j["polygons_containing_centre"], all);
  EXPECT_GT(all, 1u);
  EXPECT_LT(j["kdtree_tested_containing_centre"].get<std::uint32_t>(), all);
  EXPECT_LE(j["kdtree_tested_containing_centre"].get<std::uint32_t>(),
            j["kdtree_polygons_tested"].get<std::uint32_t>());
  EXPECT_GT(j["kdtree_nodes_visited"].get<std::uint32_t>(), 0u);
  const Outcome text = run("pick --scene " + scene("rooms.json") + " --pixel 250,120");
  ASSERT_EQ(text.exit_code, 0) << text.output;
  EXPECT_NE(text.output.find(std::to_string(all) + " polygon(s) contain the pixel centre"),
            std::string::npos)
      << text.output;
}

TEST_F(AccelCli, PickOutsideTheImageOrMalformedIsAUsageError) {
  for (const char* bad : {"480,0", "-1,3", "3", "a,b", "1,2,3"}) {
    const Outcome o = run("pick --scene " + scene("default.json") + " --pixel " + bad);
    EXPECT_EQ(o.exit_code, 2) << bad << ": " << o.output;
    EXPECT_NE(o.output.find("--pixel"), std::string::npos) << o.output;
  }
}

TEST_F(AccelCli, PvsTablesEveryCellAndFindsNoSetMissingWhatIsSeen) {
  const fs::path out = dir_ / "pvs.json";
  const Outcome o = run("pvs --scene " + scene("rooms.json") +
                        " --positions 1 --face-size 24 --json '" + out.string() + "'");
  ASSERT_EQ(o.exit_code, 0) << o.output;
  EXPECT_NE(o.output.find("room_3_2"), std::string::npos);
  EXPECT_EQ(o.output.find("NOT A SUPERSET"), std::string::npos) << o.output;
  std::ifstream in(out);
  const nlohmann::json j = nlohmann::json::parse(in);
  ASSERT_EQ(j["region"]["cells"].size(), 12u);
  for (const auto& cell : j["region"]["cells"]) EXPECT_EQ(cell["seen_outside_set"], 0);
  EXPECT_LE(j["point"]["seen"].get<int>(), static_cast<int>(j["point"]["pvs_polygons"].size()));
}

TEST_F(AccelCli, RenderDrawsAHeatMapOfKdTreeNodesVisited) {
  const fs::path heat = dir_ / "nodes.png";
  const Outcome o = run("render --scene " + scene("default.json") +
                        " --algo raycast-kdtree --out '" + (dir_ / "c.png").string() +
                        "' --heat '" + heat.string() + "' --heat-counter nodes_visited");
  ASSERT_EQ(o.exit_code, 0) << o.output;
  EXPECT_GT(fs::file_size(heat), 1000u);
  const Outcome bad = run("render --scene " + scene("default.json") + " --algo zbuffer --out '" +
                          (dir_ / "c.png").string() + "' --heat '" + heat.string() +
                          "' --heat-counter nodes_visited");
  EXPECT_EQ(bad.exit_code, 2);
  EXPECT_NE(bad.output.find("depth_complexity"), std::string::npos) << bad.output;
}

TEST_F(AccelCli, TheRayBenchTimesTheKdTreeBesideEmbreeAndCountsDisagreements) {
  const Outcome o = run("bench --family rays --sizes 10,200 --size 64x48 --repeat 1 --out '" +
                        dir_.string() + "'");
  ASSERT_EQ(o.exit_code, 0) << o.output;
  std::ifstream in(dir_ / "rays.json");
  const nlohmann::json j = nlohmann::json::parse(in);
  ASSERT_EQ(j["rows"].size(), 4u) << "two sizes, one and two threads";
  for (const auto& row : j["rows"]) {
    EXPECT_GT(row["kdtree_trace_ms"].get<double>(), 0.0);
    if (row.contains("embree_trace_ms")) {
      EXPECT_LT(row["pixels_differing"].get<double>(), 0.01 * 64 * 48)
          << "float hits differ only at edges";
    }
  }
  EXPECT_TRUE(fs::exists(dir_ / "rays.csv"));
}

}  // namespace
