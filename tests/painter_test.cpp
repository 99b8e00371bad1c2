// The painter's algorithm (depth sort): each ordering test settles the pairs it was built for,
// cycles and interpenetration are split or refused as asked, and the painted ids equal the
// reference's (raycast) pixel for pixel, on hand-made scenes and on random ones.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <numbers>
#include <random>

#include "geometry/polygon_area.h"
#include "measure/id_difference.h"
#include "measure/triangle_soup.h"
#include "pipeline/screen_scene.h"
#include "test_scenes.h"
#include "visibility/run.h"

namespace cgw {
namespace {

constexpr int kWidth = 64;
constexpr int kHeight = 48;
const OptionValues kSplit{{"painter-cycles", "split"}};

// A polygon given in window pixels (x right, y down) with a world depth per vertex (nearer =
// larger z), on test::pixel_scene's orthographic camera.
PolygonId add_polygon(Scene& s, const std::vector<glm::dvec3>& window) {
  Polygon p;
  p.id = static_cast<PolygonId>(s.polygons.size() + 1);
  for (const glm::dvec3& w : window) p.vertices.push_back({w.x, s.image.height - w.y, w.z});
  s.polygons.push_back(p);
  return p.id;
}

// A bar of half-width `half` along the segment a -> b, at depth za at a and zb at b.
PolygonId add_bar(Scene& s, glm::dvec2 a, glm::dvec2 b, double half, double za, double zb) {
  const glm::dvec2 along = glm::normalize(b - a);
  const glm::dvec2 side = glm::dvec2(-along.y, along.x) * half;
  return add_polygon(s, {{a.x - side.x, a.y - side.y, za},
                         {b.x - side.x, b.y - side.y, zb},
                         {b.x + side.x, b.y + side.y, zb},
                         {a.x + side.x, a.y + side.y, za}});
}

// Three bars in a triangle, each lying over the next at one end and under the previous at
// the other: A over B (top right), B over C (bottom), C over A (top left).
Scene three_bar_cycle() {
  Scene s = test::pixel_scene(kWidth, kHeight);
  add_bar(s, {8, 12}, {56, 12}, 4, -1, 1);  // A
  add_bar(s, {52, 6}, {28, 42}, 4, -1, 1);  // B
  add_bar(s, {12, 6}, {36, 42}, 4, 1, -1);  // C
  return s;
}

// Two quads crossing along the vertical line through the pixel centres x = 32.5, so the
// samples on it are exact ties (which go to the lower id).
Scene crossing_quads() {
  Scene s = test::pixel_scene(kWidth, kHeight);
  add_polygon(s, {{10, 8, -1.0227}, {54, 8, 0.9773}, {54, 40, 0.9773}, {10, 40, -1.0227}});
  add_polygon(s, {{16, 14, 1.0}, {48, 14, -1.0}, {48, 34, -1.0}, {16, 34, 1.0}});
  return s;
}

VisibilityRun run_named(const std::string& name, const Scene& scene, const OptionValues& options,
                        Trace* trace = nullptr) {
  return run_visibility(VisibilityRegistry::instance().get(name), options,
                        build_screen_scene(scene), 1, trace);
}

std::uint64_t pixels_differing_from_raycast(const Scene& scene, const VisibilityRun& run) {
  return compare_ids(run.frame, run_named("raycast", scene, {}).frame).pixels_differing;
}

double counter(const VisibilityRun& run, const char* name) {
  return run.frame.counters.get(std::string("visibility/") + name);
}

TEST(Painter, IsRegisteredAsExactWithItsOptions) {
  const VisibilityAlgorithmInfo& info = VisibilityRegistry::instance().get("painter");
  EXPECT_TRUE(info.exact);
  const auto option = [&](const std::string& name) {
    const auto it = std::find_if(info.options.begin(), info.options.end(),
                                 [&](const OptionSpec& o) { return o.name == name; });
    return it == info.options.end() ? nullptr : &*it;
  };
  ASSERT_NE(option("painter-cycles"), nullptr);
  EXPECT_EQ(option("painter-cycles")->default_value, "split");
  EXPECT_EQ(option("painter-cycles")->choices, (std::vector<std::string>{"split", "error"}));
  ASSERT_NE(option("painter-max-splits"), nullptr);
}

TEST(Painter, SplitsThreePolygonCycleAndMatchesRaycast) {
  const Scene scene = three_bar_cycle();
  const VisibilityRun run = run_named("painter", scene, kSplit);
  EXPECT_EQ(pixels_differing_from_raycast(scene, run), 0u);
  EXPECT_GE(counter(run, "cycles"), 1.0);
  EXPECT_GE(counter(run, "splits"), 1.0);
  EXPECT_EQ(counter(run, "polygons_drawn"), 3.0 + counter(run, "splits"));
  // Every bar is seen, each partly hidden by the next.
  for (PolygonId id = 1; id <= 3; ++id) {
    EXPECT_GT(std::count(run.frame.ids.begin(), run.frame.ids.end(), id), 100) << id;
  }
}

TEST(Painter, CycleErrorModeStopsNamingThePolygons) {
  const OptionValues error{{"painter-cycles", "error"}};
  try {
    run_named("painter", crossing_quads(), error);
    FAIL() << "expected an AlgorithmError";
  } catch (const AlgorithmError& e) {
    const std::string message = e.what();
    EXPECT_TRUE(message.find("polygons 1 and 2") != std::string::npos ||
                message.find("polygons 2 and 1") != std::string::npos)
        << message;
    EXPECT_NE(message.find("--painter-cycles split"), std::string::npos) << message;
  }
  try {
    run_named("painter", three_bar_cycle(), error);
    FAIL() << "expected an AlgorithmError";
  } catch (const AlgorithmError& e) {
    const std::string message = e.what();
    for (const char* id : {"1", "2", "3"}) {
      EXPECT_NE(message.find(id), std::string::npos) << message;
    }
  }
}

TEST(Painter, InterpenetratingQuadsAreSplitAndMatchRaycast) {
  const Scene scene = crossing_quads();
  const VisibilityRun run = run_named("painter", scene, kSplit);
  EXPECT_EQ(pixels_differing_from_raycast(scene, run), 0u);
  EXPECT_GE(counter(run, "splits"), 1.0);
  EXPECT_GT(std::count(run.frame.ids.begin(), run.frame.ids.end(), 1u), 100);
  EXPECT_GT(std::count(run.frame.ids.begin(), run.frame.ids.end(), 2u), 100);
}

TEST(Painter, SeparateQuadsNeedNoSwapAndAreSettledByTheirExtents) {
  Scene s = test::pixel_scene(kWidth, kHeight);
  test::add_window_polygon(s, {{4, 4}, {18, 4}, {18, 40}, {4, 40}}, -1);
  test::add_window_polygon(s, {{24, 4}, {38, 4}, {38, 40}, {24, 40}}, 0);
  // Same depth range as the first: only the extents tell them apart.
  test::add_window_polygon(s, {{44, 4}, {60, 4}, {60, 40}, {44, 40}}, -1);
  const VisibilityRun run = run_named("painter", s, kSplit);
  EXPECT_EQ(pixels_differing_from_raycast(s, run), 0u);
  EXPECT_EQ(counter(run, "swaps"), 0.0);
  EXPECT_GE(counter(run, "settled_by_extents"), 1.0);
  EXPECT_EQ(counter(run, "overdraw"), 1.0);
}

// P is a large tilted quad parallel to Q, 0.5 behind it: all of P behind Q's plane.
TEST(Painter, PBehindQsPlaneSettlesAParallelPair) {
  Scene s = test::pixel_scene(kWidth, kHeight);
  add_polygon(s, {{8, 6, -2.5}, {56, 6, 1.5}, {56, 42, 1.5}, {8, 42, -2.5}});
  add_polygon(s, {{20, 14, -1}, {44, 14, 1}, {44, 34, 1}, {20, 34, -1}});
  const VisibilityRun run = run_named("painter", s, kSplit);
  EXPECT_EQ(pixels_differing_from_raycast(s, run), 0u);
  EXPECT_GE(counter(run, "settled_by_p_behind_q_plane"), 1.0);
  EXPECT_EQ(counter(run, "swaps"), 0.0);
}

// P is tilted and pokes out in front of Q's plane at its right end; Q, small and flat, lies in
// front of P's plane over its whole extent.
TEST(Painter, QInFrontOfPsPlaneSettlesAPairThatTestBCannot) {
  Scene s = test::pixel_scene(kWidth, kHeight);
  add_polygon(s, {{8, 6, -2}, {56, 6, 2}, {56, 42, 2}, {8, 42, -2}});
  test::add_window_polygon(s, {{12, 14}, {28, 14}, {28, 34}, {12, 34}}, 0.5);
  const VisibilityRun run = run_named("painter", s, kSplit);
  EXPECT_EQ(pixels_differing_from_raycast(s, run), 0u);
  EXPECT_GE(counter(run, "settled_by_q_in_front_of_p_plane"), 1.0);
  EXPECT_EQ(counter(run, "settled_by_p_behind_q_plane"), 0.0);
}

// Two triangles whose bounding boxes overlap but whose projections do not, on planes that
// cross each other inside both: only the exact projection test settles them.
TEST(Painter, ProjectionTestSettlesTrianglesWithOverlappingBoxesOnly) {
  Scene s = test::pixel_scene(kWidth, kHeight);
  add_polygon(s, {{8, 8, -2}, {40, 8, 2}, {8, 40, -2}});
  add_polygon(s, {{56, 40, -2}, {24, 40, 2}, {56, 8, -2}});
  const VisibilityRun run = run_named("painter", s, kSplit);
  EXPECT_EQ(pixels_differing_from_raycast(s, run), 0u);
  EXPECT_GE(counter(run, "settled_by_projection"), 1.0);
  EXPECT_EQ(counter(run, "settled_by_extents"), 0.0);
  EXPECT_EQ(counter(run, "swaps"), 0.0);
}

TEST(Painter, SplitLimitStopsWithAnErrorNamingTheOption) {
  const OptionValues no_splits{{"painter-cycles", "split"}, {"painter-max-splits", "0"}};
  try {
    run_named("painter", three_bar_cycle(), no_splits);
    FAIL() << "expected an AlgorithmError";
  } catch (const AlgorithmError& e) {
    EXPECT_NE(std::string(e.what()).find("--painter-max-splits"), std::string::npos) << e.what();
  }
  EXPECT_THROW(run_named("painter", three_bar_cycle(), {{"painter-max-splits", "many"}}),
               UsageError);
}

TEST(Painter, TraceRecordsTheFinalOrderFarthestFirst) {
  Scene s = test::pixel_scene(kWidth, kHeight);
  test::add_window_polygon(s, {{10, 10}, {40, 10}, {40, 30}, {10, 30}}, 0);  // 1: middle
  test::add_window_polygon(s, {{20, 16}, {50, 16}, {50, 36}, {20, 36}}, 1);  // 2: nearest
  test::add_window_polygon(s, {{4, 4}, {30, 4}, {30, 24}, {4, 24}}, -1);     // 3: farthest
  Trace trace;
  const VisibilityRun run = run_named("painter", s, kSplit, &trace);
  EXPECT_EQ(pixels_differing_from_raycast(s, run), 0u);
  ASSERT_FALSE(trace.events().empty());
  const nlohmann::ordered_json& last = trace.events().back();
  EXPECT_EQ(last["step"], "order");
  EXPECT_EQ(last["ids"], nlohmann::ordered_json::array({3, 1, 2}));
  const auto draws = std::count_if(trace.events().begin(), trace.events().end(),
                                   [](const auto& e) { return e["step"] == "draw"; });
  EXPECT_EQ(draws, 3);
}

TEST(Painter, TraceShowsTheSwapCycleAndSplitOfTheThreeBars) {
  Trace trace;
  run_named("painter", three_bar_cycle(), kSplit, &trace);
  std::vector<std::string> steps;
  for (const auto& e : trace.events()) steps.push_back(e["step"]);
  for (const char* step : {"compare", "swap", "cycle", "split", "draw", "order"}) {
    EXPECT_NE(std::find(steps.begin(), steps.end(), step), steps.end()) << step;
  }
}

bool inside(const std::vector<glm::dvec2>& p, glm::dvec2 q) {  // even-odd rule
  bool in = false;
  for (std::size_t k = 0, j = p.size() - 1; k < p.size(); j = k++) {
    if ((p[k].y > q.y) != (p[j].y > q.y) &&
        q.x < (p[j].x - p[k].x) * (q.y - p[k].y) / (p[j].y - p[k].y) + p[k].x) {
      in = !in;
    }
  }
  return in;
}

std::vector<glm::dvec2> points_of(const nlohmann::ordered_json& list) {
  std::vector<glm::dvec2> out;
  for (const auto& p : list) out.emplace_back(p[0].get<double>(), p[1].get<double>());
  return out;
}

TEST(Painter, SplitStepRecordsWhereQsPlaneCutsPAndEachPiecesOutline) {
  const Scene scene = three_bar_cycle();
  const ScreenScene screen = build_screen_scene(scene);
  Trace trace;
  run_visibility(VisibilityRegistry::instance().get("painter"), kSplit, screen, 1, &trace);
  const auto polygon = [&](PolygonId id) -> const ScreenPolygon& {
    return *std::find_if(screen.polygons.begin(), screen.polygons.end(),
                         [&](const ScreenPolygon& p) { return p.id == id; });
  };
  int splits = 0;
  for (const auto& e : trace.events()) {
    if (e["step"] != "split" || !e["by"].is_number() || e["piece"] != 0) continue;
    ++splits;
    const ScreenPolygon& p = polygon(e["p"].get<PolygonId>());
    const ScreenPolygon& q = polygon(e["by"].get<PolygonId>());
    // The line: where the two depth planes agree, across P (its ends on P's outline).
    const std::vector<glm::dvec2> line = points_of(e["line"]);
    ASSERT_EQ(line.size(), 2u) << e.dump();
    for (const glm::dvec2& end : line) {
      EXPECT_NEAR(p.depth.at(end.x, end.y), q.depth.at(end.x, end.y), 1e-5) << e.dump();
    }
    EXPECT_GT(glm::length(line[1] - line[0]), 4.0) << "the cut crosses the bar";
    // The outlines: two pieces that tile P, the first where Q is in front.
    std::vector<glm::dvec2> whole;
    for (const glm::dvec3& v : p.window) whole.emplace_back(v.x, v.y);
    ASSERT_EQ(e["outlines"].size(), 2u);
    const std::vector<glm::dvec2> first = points_of(e["outlines"][0]);
    const std::vector<glm::dvec2> second = points_of(e["outlines"][1]);
    EXPECT_NEAR(std::abs(twice_signed_area(first)) + std::abs(twice_signed_area(second)),
                std::abs(twice_signed_area(whole)), 0.1)
        << "to the thousandth of a pixel the trace keeps";
    EXPECT_GT(std::abs(twice_signed_area(first)), 0.0);
    EXPECT_GT(std::abs(twice_signed_area(second)), 0.0);
    for (int j = 0; j < kHeight; ++j) {
      for (int i = 0; i < kWidth; ++i) {
        const glm::dvec2 c{i + 0.5, j + 0.5};
        const double gap = q.depth.at(c.x, c.y) - p.depth.at(c.x, c.y);
        if (!inside(whole, c) || std::abs(gap) < 1e-3) continue;
        EXPECT_EQ(inside(first, c), gap < 0.0) << "pixel " << i << ", " << j;
        EXPECT_EQ(inside(second, c), gap > 0.0) << "pixel " << i << ", " << j;
      }
    }
  }
  EXPECT_GE(splits, 1);
}

// A random polygon in window pixels on a random plane (sometimes the plane of an earlier
// polygon, for exact ties), partly outside the image now and then.
struct RandomScenes {
  std::mt19937 rng;
  double uniform(double lo, double hi) { return std::uniform_real_distribution<>(lo, hi)(rng); }

  Scene next(int width, int height) {
    Scene s = test::pixel_scene(width, height);
    if (uniform(0, 1) < 0.5) {
      // Perspective, framed like the orthographic camera at the plane z = 0.
      constexpr double kDistance = 60.0;
      s.camera.projection = Projection::perspective;
      s.camera.eye.z = kDistance;
      s.camera.fovy_deg = glm::degrees(2.0 * std::atan(height / 2.0 / kDistance));
    }
    const int count = std::uniform_int_distribution<>(3, 8)(rng);
    std::vector<glm::dvec3> planes;  // z = a x + b y + c in window pixels
    for (int k = 0; k < count; ++k) {
      glm::dvec3 plane{uniform(-0.15, 0.15), uniform(-0.15, 0.15), uniform(-2, 2)};
      if (!planes.empty() && uniform(0, 1) < 0.15) plane = planes[rng() % planes.size()];
      if (uniform(0, 1) < 0.2) plane.x = plane.y = 0.0;  // facing the camera
      planes.push_back(plane);
      const glm::dvec2 centre{uniform(0, width), uniform(0, height)};
      const double size = uniform(6, 0.7 * width);
      const int corners = uniform(0, 1) < 0.5 ? 3 : 4;
      // Corners at increasing angles around the centre: a simple polygon, concave at times.
      std::vector<double> angles;
      for (int c = 0; c < corners; ++c) angles.push_back(uniform(0, 2 * std::numbers::pi));
      std::sort(angles.begin(), angles.end());
      std::vector<glm::dvec3> window;
      for (double angle : angles) {
        const double r = size * uniform(0.3, 0.7);
        const double x = centre.x + r * std::cos(angle), y = centre.y + r * std::sin(angle);
        window.push_back({x, y, plane.x * x + plane.y * y + plane.z});
      }
      add_polygon(s, window);
    }
    return s;
  }
};

TEST(Painter, ThreeHundredRandomScenesMatchRaycastPixelForPixel) {
  constexpr int kScenes = 300;
  constexpr unsigned kSeed = 20240607;
  RandomScenes random{std::mt19937(kSeed)};
  double cycles = 0, splits = 0;
  for (int n = 0; n < kScenes; ++n) {
    const Scene scene = random.next(48, 36);
    const VisibilityRun run = run_named("painter", scene, kSplit);
    ASSERT_EQ(pixels_differing_from_raycast(scene, run), 0u) << "random scene " << n;
    cycles += counter(run, "cycles");
    splits += counter(run, "splits");
  }
  // The scenes are meant to be hard: cycles and interpenetration must have occurred.
  EXPECT_GT(cycles, 10.0);
  EXPECT_GT(splits, 10.0);
}

// On a scene of many small triangles most of L lies far from P on screen: the screen tiles
// (painter_tiles.h) leave those pairs untested, and the order found is still the reference's.
TEST(Painter, ScreenTilesSkipFarPairsOnLargeSoupsAndStillMatchRaycast) {
  for (const double pixels_per_triangle : {0.0, 300.0}) {
    TriangleSoupSpec spec;
    spec.triangles = 1500;
    spec.width = 320;
    spec.height = 240;
    spec.depth_complexity = pixels_per_triangle > 0 ? 0.0 : 10.0;
    spec.pixels_per_triangle = pixels_per_triangle;
    const Scene soup = make_triangle_soup(spec);
    const VisibilityRun run = run_named("painter", soup, kSplit);
    EXPECT_EQ(pixels_differing_from_raycast(soup, run), 0u) << triangle_soup_name(spec);
    const double n = static_cast<double>(soup.polygons.size());
    EXPECT_GT(counter(run, "pairs_skipped_by_tiles"), counter(run, "pairs_tested"))
        << triangle_soup_name(spec);
    EXPECT_LT(counter(run, "pairs_tested"), n * n / 8) << triangle_soup_name(spec);
  }
}

}  // namespace
}  // namespace cgw
