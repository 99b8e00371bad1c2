// run_visibility in steps (PreparedVisibility): the bench times algorithms in turns, one run of
// each per round, and must get what running each alone gets.
#include <gtest/gtest.h>

#include <filesystem>
#include <memory>
#include <vector>

#include "scene/scene_loader.h"
#include "visibility/run.h"

namespace cgw {
namespace {

Scene shipped(const char* name) {
  return load_scene(std::filesystem::path(CGW_SOURCE_DIR) / "scenes" / name);
}

TEST(VisibilityRun, AlgorithmsRunInTurnsGiveTheFramesAndCountersEachGivesAlone) {
  const Scene scene = shipped("painter_interpenetration.json");
  const ScreenScene screen = build_screen_scene(scene);
  const std::vector<const char*> names = {"raycast", "zbuffer", "painter", "scanline-zbuffer"};
  std::vector<std::unique_ptr<PreparedVisibility>> prepared;
  const OptionValues back{{"cull", "back"}};  // culling is done once, at preparation
  for (const char* name : names) {
    prepared.push_back(std::make_unique<PreparedVisibility>(
        VisibilityRegistry::instance().get(name), back, screen));
  }
  for (int round = 0; round < 3; ++round) {
    for (auto& p : prepared) EXPECT_GE(p->run_once(), 0.0);
  }
  for (std::size_t k = 0; k < names.size(); ++k) {
    const VisibilityRun in_turns = prepared[k]->finish();
    const VisibilityRun alone =
        run_visibility(VisibilityRegistry::instance().get(names[k]), back, screen, 3);
    EXPECT_EQ(in_turns.time.repeat, 3u) << names[k];
    EXPECT_EQ(in_turns.frame.ids, alone.frame.ids) << names[k];
    EXPECT_GT(in_turns.frame.counters.get("visibility/pixels_covered"), 0.0) << names[k];
    for (const Counter& c : alone.frame.counters.all()) {
      if (c.name.find("_ms") != std::string::npos || c.name.find("bytes") != std::string::npos)
        continue;
      EXPECT_EQ(in_turns.frame.counters.get(c.name), c.value) << names[k] << " " << c.name;
    }
  }
}

TEST(VisibilityRun, AnAlgorithmThatStopsAtItsLimitStopsInItsRunNotBefore) {
  const Scene scene = shipped("painter_cycle.json");
  const ScreenScene screen = build_screen_scene(scene);
  PreparedVisibility painter(VisibilityRegistry::instance().get("painter"),
                             {{"painter-cycles", "error"}}, screen);
  EXPECT_THROW(painter.run_once(), AlgorithmError);
}

}  // namespace
}  // namespace cgw
