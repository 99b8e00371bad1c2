// Cooperative cancellation: algorithms stop within a row when the flag of their thread's
// CancelScope is set, and never without a scope. The window's Cancel button relies on it.
#include "common/cancel.h"

#include <gtest/gtest.h>

#include <chrono>
#include <filesystem>
#include <thread>

#include "gui/background_runner.h"
#include "measure/triangle_soup.h"
#include "measure/visibility_experiment.h"
#include "scene/scene_loader.h"
#include "texture/texture_experiment.h"

namespace cgw {
namespace {

TEST(Cancel, NeverThrowsWithoutAScopeAndThrowsInsideOneOnceTheFlagIsSet) {
  EXPECT_NO_THROW(throw_if_cancelled());
  std::atomic<bool> flag{false};
  {
    const CancelScope scope(flag);
    EXPECT_NO_THROW(throw_if_cancelled());
    flag = true;
    EXPECT_THROW(throw_if_cancelled(), Cancelled);
    std::atomic<bool> inner{false};
    {
      const CancelScope nested(inner);
      EXPECT_NO_THROW(throw_if_cancelled()) << "the innermost scope's flag decides";
    }
    EXPECT_THROW(throw_if_cancelled(), Cancelled) << "the outer scope is back";
  }
  EXPECT_NO_THROW(throw_if_cancelled());
}

TEST(Cancel, EveryVisibilityAlgorithmOfCoreStopsWhenItsFlagIsSet) {
  const Scene soup = make_triangle_soup({.triangles = 200, .width = 64, .height = 48, .seed = 2});
  const ScreenScene screen = build_screen_scene(soup);
  std::atomic<bool> flag{true};
  const CancelScope scope(flag);
  for (const VisibilityAlgorithmInfo& info : VisibilityRegistry::instance().all()) {
    if (info.independent_peer) continue;  // GL draws in one call; it has no rows to stop at
    EXPECT_THROW(run_visibility(info, {}, screen, 1), Cancelled) << info.name;
  }
}

TEST(Cancel, TexturedFramesStopOnTheirCallersFlagAndTheThreadsAreFreeAfter) {
  const Scene scene =
      load_scene(std::filesystem::path(CGW_SOURCE_DIR) / "scenes" / "texture_checker_horizon.json");
  const TextureExperiment e = prepare_texture_experiment(scene, 1);
  FilterChoice choice;
  choice.filter = "trilinear";
  choice.threads = 2;
  {
    std::atomic<bool> flag{true};
    const CancelScope scope(flag);
    EXPECT_THROW(render_textured(scene, e.screen, e.visible, e.textures, choice), Cancelled);
  }
  // The helper threads the cancelled frame used serve the next one, which is whole.
  const TexturedFrame f = render_textured(scene, e.screen, e.visible, e.textures, choice);
  choice.threads = 1;
  const TexturedFrame one = render_textured(scene, e.screen, e.visible, e.textures, choice);
  EXPECT_GT(f.counters.get("texture/samples"), 1000);
  EXPECT_EQ(f.color, one.color);
}

TEST(Cancel, TheWindowsCancelStopsALongRunWithinMoments) {
  // Brute-force ray casting of 400,000 triangles at 320x240: 3e10 ray-polygon tests, some 25 s
  // at this machine's 0.8 ns per test, well past the deadline below, which only a stop inside
  // the run can meet.
  const Scene soup =
      make_triangle_soup({.triangles = 400000, .width = 320, .height = 240, .seed = 5});
  const gui::PaneFamily* visibility = gui::pane_families().front();
  gui::BackgroundRunner runner;
  const auto start = std::chrono::steady_clock::now();
  runner.start({{0, 0, visibility, soup, {"raycast", {}, 1, 1, false, 0}, "raycast"}});
  std::this_thread::sleep_for(std::chrono::milliseconds(200));
  ASSERT_TRUE(runner.status().busy);
  runner.cancel();
  runner.wait_idle();
  EXPECT_LT(std::chrono::steady_clock::now() - start, std::chrono::seconds(8));
  EXPECT_TRUE(runner.take_finished().empty()) << "a stopped run shows nothing";
}

}  // namespace
}  // namespace cgw
