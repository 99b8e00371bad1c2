// Warnock's area subdivision: the four relations on the window's samples, the surrounder
// shortcut only where it is exact, and the id buffer of the reference on shipped, built and
// random scenes.
#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>
#include <random>

#include "pipeline/screen_scene.h"
#include "scene/scene_loader.h"
#include "test_scenes.h"
#include "visibility/registry.h"
#include "visibility/run.h"
#include "visibility/warnock_classify.h"
#include "visibility/warnock_depth.h"

namespace cgw {
namespace {

using warnock::Relation;
using warnock::Window;

const std::filesystem::path kScenes = std::filesystem::path(CGW_SOURCE_DIR) / "scenes";

VisibilityRun run(const std::string& algorithm, const ScreenScene& screen,
                  const OptionValues& options = {}, Trace* trace = nullptr) {
  return run_visibility(VisibilityRegistry::instance().get(algorithm), options, screen, 1, trace);
}

std::size_t pixels_differing(const VisibilityFrame& a, const VisibilityFrame& b) {
  std::size_t n = 0;
  for (std::size_t k = 0; k < a.ids.size(); ++k) n += a.ids[k] != b.ids[k];
  return n;
}

double counter(const VisibilityRun& r, const std::string& name) {
  EXPECT_TRUE(r.frame.counters.has(name)) << name;
  return r.frame.counters.get(name);
}

// Classifies polygon `id` (1-based, in a scene without dropped polygons) against window w.
Relation classify_in(const Scene& scene, PolygonId id, const Window& w) {
  const ScreenScene screen = build_screen_scene(scene);
  const ScreenPolygon& p = screen.polygons.at(id - 1);
  return warnock::classify(p, warnock::sample_bounds(p, screen.width(), screen.height()), w);
}

// ---- classification -----------------------------------------------------------------------

TEST(WarnockClassify, CallsAPolygonOutsideTheWindowDisjoint) {
  Scene s = test::pixel_scene(32, 32);
  test::add_window_polygon(s, {{2, 2}, {10, 2}, {10, 10}, {2, 10}});
  EXPECT_EQ(classify_in(s, 1, {16, 16, 32, 32}), Relation::disjoint);
  // Its right edge at x = 10 lies between the sample columns 9 and 10: disjoint from x >= 10.
  EXPECT_EQ(classify_in(s, 1, {10, 0, 16, 16}), Relation::disjoint);
}

TEST(WarnockClassify, CallsAPolygonBesideTheWindowsSamplesDisjointThroughItsEdge) {
  // A triangle whose bounding box overlaps the window but whose hypotenuse passes outside it.
  Scene s = test::pixel_scene(32, 32);
  test::add_window_polygon(s, {{0, 0}, {20, 0}, {0, 20}});
  EXPECT_EQ(classify_in(s, 1, {12, 12, 18, 18}), Relation::disjoint);
}

TEST(WarnockClassify, CallsAPolygonInsideTheWindowContained) {
  Scene s = test::pixel_scene(32, 32);
  test::add_window_polygon(s, {{3, 3}, {12, 4}, {8, 13}});
  EXPECT_EQ(classify_in(s, 1, {0, 0, 16, 16}), Relation::contained);
}

TEST(WarnockClassify, CallsAPolygonCrossingTheWindowIntersecting) {
  Scene s = test::pixel_scene(32, 32);
  test::add_window_polygon(s, {{4, 4}, {24, 4}, {24, 24}, {4, 24}});
  EXPECT_EQ(classify_in(s, 1, {16, 16, 32, 32}), Relation::intersecting);
}

TEST(WarnockClassify, CallsAPolygonCoveringEveryWindowSampleSurrounding) {
  Scene s = test::pixel_scene(32, 32);
  test::add_window_polygon(s, {{4, 4}, {24, 4}, {24, 24}, {4, 24}});
  EXPECT_EQ(classify_in(s, 1, {8, 8, 16, 16}), Relation::surrounding);
  // Edges on whole pixels run between samples: the polygon's own square is surrounded.
  EXPECT_EQ(classify_in(s, 1, {4, 4, 24, 24}), Relation::surrounding);
}

TEST(WarnockClassify, NeverCallsAPolygonWithAnEdgeThroughTheWindowsSamplesSurrounding) {
  // Left edge at x = 8.5 runs through the samples of column 8: covered by the top-left rule,
  // but the classifier only promises what it can prove without testing each sample.
  Scene s = test::pixel_scene(32, 32);
  test::add_window_polygon(s, {{8.5, 2}, {30, 2}, {30, 30}, {8.5, 30}});
  EXPECT_EQ(classify_in(s, 1, {8, 8, 16, 16}), Relation::intersecting);
  EXPECT_EQ(classify_in(s, 1, {9, 8, 16, 16}), Relation::surrounding);
}

TEST(WarnockClassify, TellsTheNotchOfAConcavePolygonFromItsBody) {
  // A "U": the notch [12, 20] x [4, 20] is outside, the bars and the bottom are inside.
  Scene s = test::pixel_scene(32, 32);
  test::add_window_polygon(
      s, {{4, 4}, {12, 4}, {12, 20}, {20, 20}, {20, 4}, {28, 4}, {28, 28}, {4, 28}});
  EXPECT_EQ(classify_in(s, 1, {13, 6, 19, 18}), Relation::disjoint);
  EXPECT_EQ(classify_in(s, 1, {5, 5, 11, 27}), Relation::surrounding);
  EXPECT_EQ(classify_in(s, 1, {5, 21, 27, 27}), Relation::surrounding);
  EXPECT_EQ(classify_in(s, 1, {8, 8, 24, 24}), Relation::intersecting);
}

TEST(WarnockDepth, ASurrounderInFrontAtTheCornersIsInFrontEverywhere) {
  Scene s = test::pixel_scene(16, 16);
  test::add_window_polygon(s, {{0, 0}, {16, 0}, {16, 16}, {0, 16}}, 2.0);
  test::add_window_polygon(s, {{0, 0}, {16, 0}, {16, 16}, {0, 16}}, 1.0);
  const ScreenScene screen = build_screen_scene(s);
  std::uint64_t comparisons = 0;
  const Window w{0, 0, 16, 16};
  EXPECT_TRUE(warnock::in_front_everywhere(screen.polygons[0], screen.polygons[1], w, comparisons));
  EXPECT_FALSE(
      warnock::in_front_everywhere(screen.polygons[1], screen.polygons[0], w, comparisons));
  EXPECT_GT(comparisons, 0u);
}

TEST(WarnockDepth, EqualPlanesLetTheLowerIdBeInFrontAndNeverTheHigher) {
  Scene s = test::pixel_scene(16, 16);
  test::add_window_polygon(s, {{0, 0}, {16, 0}, {16, 16}, {0, 16}}, 1.0);
  test::add_window_polygon(s, {{0, 0}, {16, 0}, {16, 16}, {0, 16}}, 1.0);
  const ScreenScene screen = build_screen_scene(s);
  std::uint64_t comparisons = 0;
  const Window w{0, 0, 16, 16};
  EXPECT_TRUE(warnock::in_front_everywhere(screen.polygons[0], screen.polygons[1], w, comparisons));
  EXPECT_FALSE(
      warnock::in_front_everywhere(screen.polygons[1], screen.polygons[0], w, comparisons));
}

TEST(WarnockDepth, PlanesCrossingInsideTheWindowAreNotInFrontEitherWay) {
  Scene s = test::pixel_scene(16, 16);
  test::add_window_polygon(s, {{0, 0}, {16, 0}, {16, 16}, {0, 16}}, 0.0);
  Polygon tilted;  // z from -1 at x = 0 to +1 at x = 16: crosses the first at x = 8
  tilted.id = 2;
  tilted.vertices = {{0, 16, -1}, {16, 16, 1}, {16, 0, 1}, {0, 0, -1}};
  s.polygons.push_back(tilted);
  const ScreenScene screen = build_screen_scene(s);
  std::uint64_t comparisons = 0;
  const Window w{0, 0, 16, 16};
  EXPECT_FALSE(
      warnock::in_front_everywhere(screen.polygons[0], screen.polygons[1], w, comparisons));
  EXPECT_FALSE(
      warnock::in_front_everywhere(screen.polygons[1], screen.polygons[0], w, comparisons));
  EXPECT_TRUE(warnock::in_front_everywhere(screen.polygons[1], screen.polygons[0], {9, 0, 16, 16},
                                           comparisons));
}

// ---- whole runs ---------------------------------------------------------------------------

TEST(Warnock, IsRegisteredAsExact) {
  const VisibilityAlgorithmInfo& info = VisibilityRegistry::instance().get("warnock");
  EXPECT_TRUE(info.exact);
  EXPECT_FALSE(info.is_reference);
}

TEST(Warnock, DecidesASingleFullScreenPolygonAtLevelZeroWithOneWindow) {
  Scene s = test::pixel_scene(37, 29);
  test::add_window_polygon(s, {{0, 0}, {37, 0}, {37, 29}, {0, 29}});
  const VisibilityRun r = run("warnock", build_screen_scene(s));
  EXPECT_EQ(counter(r, "visibility/windows"), 1.0);
  EXPECT_EQ(counter(r, "visibility/windows/level_0"), 1.0);
  EXPECT_EQ(counter(r, "visibility/max_depth"), 0.0);
  EXPECT_EQ(counter(r, "visibility/classified_surrounding"), 1.0);
  EXPECT_EQ(counter(r, "visibility/windows_by_rule/surrounder_in_front"), 1.0);
  EXPECT_EQ(std::count(r.frame.ids.begin(), r.frame.ids.end(), 1u), 37 * 29);
}

TEST(Warnock, PaintsALoneSmallPolygonInTheRootWindowWithoutSubdividing) {
  Scene s = test::pixel_scene(40, 30);
  test::add_window_polygon(s, {{5.3, 4.1}, {31.7, 9.9}, {12.2, 25.5}});
  const ScreenScene screen = build_screen_scene(s);
  const VisibilityRun r = run("warnock", screen);
  EXPECT_EQ(counter(r, "visibility/windows"), 1.0);
  EXPECT_EQ(counter(r, "visibility/windows_by_rule/single_polygon"), 1.0);
  EXPECT_EQ(counter(r, "visibility/classified_contained"), 1.0);
  EXPECT_EQ(pixels_differing(r.frame, run("raycast", screen).frame), 0u);
}

TEST(Warnock, MatchesRaycastWhenEdgesLieOnSubdivisionLines) {
  const ScreenScene screen = build_screen_scene(load_scene(kScenes / "warnock_grid_edges.json"));
  const VisibilityRun r = run("warnock", screen);
  EXPECT_EQ(pixels_differing(r.frame, run("raycast", screen).frame), 0u);
  // The top-right quadrant polygon is exactly the level-1 window [32, 64) x [0, 32): there it
  // surrounds and is in front, so that window is painted in one step.
  Trace trace;
  run("warnock", screen, {}, &trace);
  bool quadrant_in_one_step = false;
  for (const auto& e : trace.events()) {
    if (e["x0"] == 32 && e["y0"] == 0 && e["x1"] == 64 && e["y1"] == 32) {
      quadrant_in_one_step = e["level"] == 1 && e["rule"] == "surrounder";
    }
  }
  EXPECT_TRUE(quadrant_in_one_step);
}

TEST(Warnock, TakesTheSurrounderShortcutOnlyWhereNoPolygonPiercesTheSurrounder) {
  const ScreenScene screen = build_screen_scene(load_scene(kScenes / "warnock_surrounder.json"));
  const VisibilityFrame ref = run("raycast", screen).frame;
  Trace trace;
  const VisibilityRun r = run("warnock", screen, {}, &trace);
  ASSERT_FALSE(trace.truncated());
  EXPECT_EQ(pixels_differing(r.frame, ref), 0u);
  const PolygonId surrounder = 1, piercer = 2;
  // The reference sees the piercing quad: the corner samples alone do not decide the image.
  EXPECT_GT(std::count(ref.ids.begin(), ref.ids.end(), piercer), 50);

  int shortcut_with_piercer = 0, pixel_windows = 0;
  for (const auto& e : trace.events()) {
    const int x0 = e["x0"], y0 = e["y0"], x1 = e["x1"], y1 = e["y1"];
    bool piercer_relevant = false, piercer_seen = false;
    for (const auto& p : e["polygons"]) piercer_relevant |= p["id"] == piercer;
    for (int j = y0; j < y1; ++j)
      for (int i = x0; i < x1; ++i) piercer_seen |= ref.ids[ref.index(i, j)] == piercer;
    if (e["rule"] == "surrounder" && e["id"] == surrounder) {
      // Never where the quad shows through ...
      EXPECT_FALSE(piercer_seen) << e.dump();
      // ... but also taken where the quad is in the window, hidden behind the plane.
      shortcut_with_piercer += piercer_relevant;
    }
    pixel_windows += e["rule"] == "pixel";
  }
  EXPECT_GT(shortcut_with_piercer, 0);
  EXPECT_GT(pixel_windows, 0) << "the crossing line is resolved at the pixel centres";
  EXPECT_EQ(counter(r, "visibility/leaf_pixels"), static_cast<double>(pixel_windows));
  EXPECT_GT(counter(r, "visibility/hidden_by_surrounder"), 0.0);
}

TEST(Warnock, MatchesRaycastOnEveryShippedScene) {
  for (const auto& entry : std::filesystem::directory_iterator(kScenes)) {
    if (entry.path().extension() != ".json") continue;
    const ScreenScene screen = build_screen_scene(load_scene(entry.path()));
    EXPECT_EQ(pixels_differing(run("warnock", screen).frame, run("raycast", screen).frame), 0u)
        << entry.path().filename();
  }
}

TEST(Warnock, CountsEveryWindowOnceByLevelAndByRuleAndEveryPixelOnceByRule) {
  const ScreenScene screen = build_screen_scene(load_scene(kScenes / "default.json"));
  const VisibilityRun r = run("warnock", screen);
  const double windows = counter(r, "visibility/windows");
  double by_level = 0.0;
  for (int l = 0; l <= static_cast<int>(counter(r, "visibility/max_depth")); ++l) {
    by_level += counter(r, "visibility/windows/level_" + std::to_string(l));
  }
  EXPECT_EQ(by_level, windows);
  double by_rule = 0.0, pixels = 0.0;
  for (const char* rule :
       {"empty", "single_polygon", "surrounder_in_front", "pixel", "depth_limit", "subdivided"}) {
    by_rule += counter(r, std::string("visibility/windows_by_rule/") + rule);
    if (std::string(rule) != "subdivided") {
      pixels += counter(r, std::string("visibility/pixels_by_rule/") + rule);
    }
  }
  EXPECT_EQ(by_rule, windows);
  EXPECT_EQ(pixels, static_cast<double>(r.frame.pixel_count()));
  EXPECT_EQ(counter(r, "visibility/leaf_pixels"), counter(r, "visibility/windows_by_rule/pixel"));
  EXPECT_LT(windows, 2.0 * static_cast<double>(r.frame.pixel_count()));
}

TEST(Warnock, DepthComplexityMeansWhatItMeansForTheReference) {
  const ScreenScene screen = build_screen_scene(load_scene(kScenes / "default.json"));
  EXPECT_EQ(run("warnock", screen).frame.depth_complexity,
            run("raycast", screen).frame.depth_complexity);
}

TEST(Warnock, FallsBackToPixelCentresAtTheDepthLimitAndStillMatches) {
  const ScreenScene screen = build_screen_scene(load_scene(kScenes / "default.json"));
  const VisibilityFrame ref = run("raycast", screen).frame;
  for (const char* depth : {"0", "2", "5"}) {
    const VisibilityRun r = run("warnock", screen, {{"warnock-max-depth", depth}});
    EXPECT_EQ(pixels_differing(r.frame, ref), 0u) << depth;
    EXPECT_LE(counter(r, "visibility/max_depth"), std::stod(depth));
    EXPECT_GT(counter(r, "visibility/windows_by_rule/depth_limit"), 0.0) << depth;
  }
}

TEST(Warnock, ThrowsNamingTheOptionWhenTheWindowLimitIsExceeded) {
  const ScreenScene screen = build_screen_scene(load_scene(kScenes / "default.json"));
  try {
    run("warnock", screen, {{"warnock-max-windows", "100"}});
    FAIL() << "expected AlgorithmError";
  } catch (const AlgorithmError& e) {
    EXPECT_NE(std::string(e.what()).find("--warnock-max-windows"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("100"), std::string::npos) << e.what();
  }
}

TEST(Warnock, RejectsOptionValuesThatAreNotCounts) {
  const ScreenScene screen = build_screen_scene(load_scene(kScenes / "diagonal_split.json"));
  EXPECT_THROW(run("warnock", screen, {{"warnock-max-depth", "deep"}}), UsageError);
  EXPECT_THROW(run("warnock", screen, {{"warnock-max-windows", "-3"}}), UsageError);
  EXPECT_THROW(run("warnock", screen, {{"warnock-max-windows", "0"}}), UsageError);
}

TEST(Warnock, RecordsOneTraceEventPerWindowEachWithABoundedPolygonList) {
  const ScreenScene screen = build_screen_scene(load_scene(kScenes / "default.json"));
  Trace trace(1'000'000);
  const VisibilityRun r = run("warnock", screen, {}, &trace);
  ASSERT_FALSE(trace.truncated());
  EXPECT_EQ(static_cast<double>(trace.events().size()), counter(r, "visibility/windows"));
  const auto& root = trace.events().front();
  EXPECT_EQ(root["step"], "window");
  EXPECT_EQ(root["x0"], 0);
  EXPECT_EQ(root["x1"], screen.width());
  EXPECT_EQ(root["level"], 0);
  for (const auto& e : trace.events()) {
    EXPECT_LE(e["polygons"].size(), 16u);
    EXPECT_LE(e["polygons"].size(), e["relevant"].get<std::size_t>());
  }
}

// ---- random scenes ------------------------------------------------------------------------

// 3-8 triangles, parallelograms and concave darts in a small box, so that they overlap and
// pierce each other; odd image sizes (thin ones too), perspective and orthographic.
Scene random_scene(std::uint32_t seed) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> unit(-1.0, 1.0);
  const int sizes[][2] = {{37, 29}, {31, 41}, {17, 9},  {1, 23}, {23, 1},
                          {45, 45}, {64, 48}, {13, 13}, {2, 19}};
  const auto& size = sizes[seed % std::size(sizes)];
  Scene s;
  s.source = "random " + std::to_string(seed);
  s.image.width = size[0];
  s.image.height = size[1];
  if (seed % 3 == 0) {
    s.camera.projection = Projection::orthographic;
    s.camera.ortho_height = 4.0;
  }
  const int count = 3 + static_cast<int>(rng() % 6);
  for (int k = 0; k < count; ++k) {
    const double scale = 1.0 + 2.0 * (unit(rng) + 1.0);  // up to 5: some cover the image
    const glm::dvec3 a{unit(rng), unit(rng), 1.5 * unit(rng)};
    const glm::dvec3 u = scale * glm::dvec3{unit(rng), unit(rng), unit(rng)};
    const glm::dvec3 v = scale * glm::dvec3{unit(rng), unit(rng), unit(rng)};
    Polygon p;
    p.id = static_cast<PolygonId>(k + 1);
    switch (rng() % 3) {
      case 0:
        p.vertices = {a, a + u, a + v};
        break;
      case 1:
        p.vertices = {a, a + u, a + u + v, a + v};
        break;
      default:
        p.vertices = {a, a + u, a + 0.3 * (u + v), a + v};
        break;  // reflex corner
    }
    s.polygons.push_back(p);
  }
  return s;
}

TEST(Warnock, MatchesRaycastOnThreeHundredRandomSmallScenes) {
  constexpr std::uint32_t kScenesToTry = 300;
  double surrounder_windows = 0.0, hidden = 0.0, leaves = 0.0;
  for (std::uint32_t seed = 1; seed <= kScenesToTry; ++seed) {
    const ScreenScene screen = build_screen_scene(random_scene(seed));
    const VisibilityRun r = run("warnock", screen);
    const VisibilityRun ref = run("raycast", screen);
    ASSERT_EQ(pixels_differing(r.frame, ref.frame), 0u) << "seed " << seed;
    ASSERT_EQ(r.frame.depth_complexity, ref.frame.depth_complexity) << "seed " << seed;
    surrounder_windows += counter(r, "visibility/windows_by_rule/surrounder_in_front");
    hidden += counter(r, "visibility/hidden_by_surrounder");
    leaves += counter(r, "visibility/leaf_pixels");
  }
  // The scenes exercise every rule, the surrounder shortcut with polygons behind it included.
  EXPECT_GT(surrounder_windows, 0.0);
  EXPECT_GT(hidden, 0.0);
  EXPECT_GT(leaves, 0.0);
}

}  // namespace
}  // namespace cgw
