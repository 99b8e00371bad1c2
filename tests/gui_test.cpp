// The window's parts, in-process: pane specs, a visibility pane against run_visibility(), a pane
// as a recipe (every stage's combo from its registry, the image render_frame's, the shading
// family's error against exact shading), views, the summary's best values, the scatter plot's
// Pareto front and bench loading, camera moves, the trace player, the worker thread, and the app
// itself drawn headless (lights edited, panes varying the shading stage).
#include <gtest/gtest.h>
#include <imgui.h>
#include <imgui_internal.h>

#include <algorithm>
#include <chrono>
#include <filesystem>
#include <fstream>
#include <limits>
#include <set>
#include <thread>

#include "frame/pane_model.h"
#include "gui/app.h"
#include "gui/background_runner.h"
#include "gui/camera_control.h"
#include "gui/headless.h"
#include "gui/probe_pin.h"
#include "gui/scatter_plot.h"
#include "gui/summary_table.h"
#include "gui/trace_player.h"
#include "gui/views.h"
#include "report/bench_report.h"
#include "scene/scene_loader.h"
#include "visibility/registry.h"
#include "visibility/run.h"

namespace {

namespace fs = std::filesystem;
using namespace cgw;
using namespace cgw::gui;

const fs::path kScenes = fs::path(CGW_SOURCE_DIR) / "scenes";

std::shared_ptr<const PaneOutput> run_spec(const std::string& spec_text, const Scene& scene,
                                           std::uint64_t version, bool trace = true,
                                           const Recipe& recipe = {},
                                           Stage bare_stage = Stage::visibility) {
  const PaneSpec spec = parse_pane_spec(spec_text, bare_stage);
  PaneRequest request;
  request.algorithm = spec.algorithm;
  request.options = spec.options;
  request.scene_version = version;
  request.record_trace = trace;
  request.recipe = recipe;
  request.stage = spec.stage;
  const std::atomic<bool> cancel{false};
  auto out = cgw::run_pane(scene, *spec.family, request, cancel);
  if (!out) throw std::runtime_error("no output for " + spec_text);
  if (!out->failure.empty()) throw std::runtime_error(spec_text + ": " + out->failure);
  return out;
}

TEST(GuiPaneSpec, ParsesFamilyAlgorithmAndOptionsAndFillsDefaults) {
  const PaneSpec spec = parse_pane_spec("visibility/zbuffer:depth-format=fixed16");
  EXPECT_EQ(spec.family, find_pane_family("visibility"));
  EXPECT_EQ(spec.stage, Stage::visibility);
  EXPECT_EQ(spec.algorithm, "zbuffer");
  EXPECT_EQ(spec.options.at("depth-format"), "fixed16");
  EXPECT_EQ(spec.options.count("cull"), 0u) << "culling is a stage of its own, not an option";
  // Written as an option, the cull stage is kept for set_stage() to apply to the recipe.
  const PaneSpec culled = parse_pane_spec("zbuffer:cull=back+frustum");
  Recipe culled_recipe;
  set_stage(culled_recipe, culled.stage, culled.algorithm, culled.options);
  EXPECT_EQ(culled_recipe.cull, "back+frustum");
  EXPECT_EQ(culled_recipe.visibility.options.count("cull"), 0u);
  EXPECT_EQ(parse_pane_spec("painter").family, find_pane_family("visibility"));
  // A spec without a family sets the stage --vary names, in that stage's family.
  const PaneSpec gouraud = parse_pane_spec("gouraud", Stage::shading);
  EXPECT_EQ(gouraud.family, find_pane_family("shading"));
  EXPECT_EQ(gouraud.stage, Stage::shading);
  EXPECT_EQ(parse_pane_spec("lambert", Stage::illumination).family, find_pane_family("shading"));
  EXPECT_EQ(parse_pane_spec("shading/phong").stage, Stage::shading);
  EXPECT_THROW(parse_pane_spec("zbuffer", Stage::shading), UsageError);
  EXPECT_THROW(parse_pane_spec("nosuch"), UsageError);
  EXPECT_THROW(parse_pane_spec("texture-x/zbuffer"), UsageError);
  EXPECT_THROW(parse_pane_spec("zbuffer:depth-format=fixed3"), UsageError);
  EXPECT_THROW(parse_pane_spec("zbuffer:depth-format"), UsageError);
  EXPECT_EQ(short_label("zbuffer:depth-format=fixed16:cull=back"), "zbuffer fixed16 back");
  EXPECT_EQ(short_label("painter"), "painter");
}

TEST(GuiVisibilityFamily, OffersEveryRegisteredAlgorithmWithItsOptions) {
  const std::vector<StageAlgorithm> entries = stage_algorithms(Stage::visibility);
  const auto& registered = VisibilityRegistry::instance().all();
  ASSERT_EQ(entries.size(), registered.size());
  for (std::size_t k = 0; k < entries.size(); ++k) {
    EXPECT_EQ(entries[k].name, registered[k].name);
    EXPECT_EQ(entries[k].options.size(), registered[k].options.size());
    EXPECT_EQ(entries[k].is_reference, registered[k].is_reference);
  }
}

TEST(GuiVisibilityFamily, PaneShowsWhatRunVisibilityComputes) {
  const Scene scene = load_scene(kScenes / "default.json");
  const auto out = run_spec("painter", scene, new_scene_version());
  const ScreenScene screen = build_screen_scene(scene);
  const VisibilityRun direct =
      run_visibility(VisibilityRegistry::instance().get("painter"), {}, screen);
  ASSERT_EQ(out->width, scene.image.width);
  ASSERT_EQ(out->identity.size(), direct.frame.ids.size());
  EXPECT_TRUE(std::equal(direct.frame.ids.begin(), direct.frame.ids.end(), out->identity.begin()));
  EXPECT_EQ(out->pixels_differing, 0u);
  EXPECT_EQ(out->counters.get("visibility/swaps"), direct.frame.counters.get("visibility/swaps"));
  ASSERT_FALSE(out->layers.empty());
  EXPECT_EQ(out->layers[0].values, direct.frame.depth_complexity);
  // The probe names the polygon seen at the pixel.
  const int x = scene.image.width / 2, y = scene.image.height / 2;
  const PolygonId id = direct.frame.ids[direct.frame.index(x, y)];
  ASSERT_NE(id, kBackgroundId);
  const std::vector<std::string> lines = out->probe(x, y);
  ASSERT_FALSE(lines.empty());
  EXPECT_EQ(lines[0].rfind("id " + std::to_string(id), 0), 0u) << lines[0];
  EXPECT_GT(out->trace_steps(), 0u);
}

// The probe's depth complexity is the same in every pane (nine walls at this pixel of the
// rooms); a kd-tree pane adds its own count, the one polygon its ray tested and hit.
TEST(GuiVisibilityFamily, ProbeSaysTheSameDepthComplexityInEveryPaneAndTheTreesHitsApart) {
  const Scene scene = load_scene(kScenes / "rooms.json");
  const std::uint64_t version = new_scene_version();
  std::vector<std::string> complexity;
  for (const char* algorithm : {"raycast", "raycast-kdtree", "zbuffer"}) {
    const std::vector<std::string> lines =
        run_spec(algorithm, scene, version, false)->probe(250, 120);
    const auto line = std::find_if(lines.begin(), lines.end(), [](const std::string& l) {
      return l.rfind("depth complexity ", 0) == 0;
    });
    ASSERT_NE(line, lines.end()) << algorithm;
    complexity.push_back(line->substr(0, line->find(',')));
    if (std::string(algorithm) == "raycast-kdtree") {
      EXPECT_NE(line->find("hits among tested 1"), std::string::npos) << *line;
    }
  }
  EXPECT_EQ(complexity[0], "depth complexity 9");
  EXPECT_EQ(complexity[1], complexity[0]);
  EXPECT_EQ(complexity[2], complexity[0]);
}

TEST(GuiVisibilityFamily, ErrorIsNonZeroExactlyWhereTheIdDiffersFromRayCasting) {
  const Scene scene = load_scene(kScenes / "depth_precision_1e4.json");
  const auto out = run_spec("zbuffer:depth-format=fixed16", scene, new_scene_version(), false);
  const ScreenScene screen = build_screen_scene(scene);
  const VisibilityRun reference =
      run_visibility(VisibilityRegistry::instance().get("raycast"), {}, screen);
  std::uint64_t differing = 0;
  for (std::size_t k = 0; k < out->identity.size(); ++k) {
    const bool differs = out->identity[k] != reference.frame.ids[k];
    differing += differs;
    if (differs != (out->error[k] > 0.0f)) {
      ADD_FAILURE() << "pixel " << k << ": differs " << differs << ", error " << out->error[k];
      break;
    }
  }
  EXPECT_GT(differing, 0u) << "fixed16 is coarser than this scene's gaps";
  EXPECT_EQ(out->pixels_differing, differing);
  const View view = make_view(*out, {ViewMode::error, "", 0, 0.0f, nullptr, 1});
  EXPECT_EQ(view.pixels_marked, differing);
}

TEST(GuiPaneRecipe, EveryStagesComboListsItsRegistrysValues) {
  for (const StageDescription& d : frame_stages()) {
    std::vector<std::string> names;
    for (const StageAlgorithm& a : stage_algorithms(d.stage)) names.push_back(a.name);
    EXPECT_EQ(names, stage_values(d.stage)) << d.name;
  }
  // Shading and illumination are in every pane's recipe, whatever its family.
  Recipe recipe;
  set_stage(recipe, Stage::shading, "phong", {});
  set_stage(recipe, Stage::illumination, "phong", {});
  EXPECT_EQ(pane_label(recipe, Stage::visibility), "zbuffer / shading phong / illumination phong");
  EXPECT_EQ(pane_label(recipe, Stage::shading), "phong / illumination phong");
  set_stage(recipe, Stage::visibility, "zbuffer", {{"depth-format", "fixed16"}});
  EXPECT_EQ(recipe.visibility.label, "zbuffer:depth-format=fixed16");
  EXPECT_EQ(stage_options(recipe, Stage::visibility).at("threads"), "1")
      << "completed with the defaults";
  EXPECT_THROW(set_stage(recipe, Stage::shading, "nosuch", {}), UsageError);
}

TEST(GuiPaneRecipe, ImageIsRenderFramesAndTheShadingErrorIsAgainstExactShading) {
  const Scene scene = load_scene(kScenes / "shading_spheres.json");
  const std::uint64_t version = new_scene_version();
  const ScreenScene screen = build_screen_scene(scene);
  const auto flat = run_spec("shading/flat", scene, version, false);
  Recipe recipe;
  recipe.set(Stage::shading, "flat");
  const Frame direct = render_frame(scene, screen, recipe);
  EXPECT_EQ(flat->image.pixels, direct.image().pixels);
  EXPECT_EQ(flat->reference, reference_recipe(recipe).label());
  const Frame exact = render_frame(scene, screen, reference_recipe(recipe));
  EXPECT_DOUBLE_EQ(flat->counters.get("error/rmse"), compare_frames(direct, exact).error.rmse);
  EXPECT_GT(flat->pixels_differing, 100u) << "flat shading shows the facets";
  EXPECT_EQ(flat->layers.at(0).name, "lights per pixel");
  EXPECT_EQ(flat->layers.at(0).values, direct.shaded.lights);
  const auto same = run_spec("shading/exact", scene, version, false);
  EXPECT_EQ(same->pixels_differing, 0u);
  EXPECT_EQ(same->reference_frame, same->frame) << "the reference is its own";
  // A visibility pane with a lit recipe: its image is lit, its error still the ids'.
  Recipe lit;
  lit.set(Stage::shading, "phong");
  const auto painter = run_spec("painter", scene, version, false, lit);
  lit.set(Stage::visibility, "painter");
  EXPECT_EQ(painter->image.pixels, render_frame(scene, screen, lit).image().pixels);
  EXPECT_EQ(painter->label, "painter / shading phong");
  EXPECT_EQ(painter->reference, "raycast");
  EXPECT_EQ(painter->layers.at(0).name, "depth complexity");
}

TEST(GuiViews, DiffMarksThePixelsWhereTwoPanesSeeDifferentPolygons) {
  PaneOutput a, b;
  a.label = "a";
  b.label = "b";
  a.width = b.width = 3;
  a.height = b.height = 2;
  a.image = Image8(3, 2, {10, 200, 30});
  b.image = a.image;
  a.identity = {1, 2, 3, 4, 5, 6};
  b.identity = {1, 2, 9, 4, 9, 6};
  const View view = make_view(a, {ViewMode::diff, "", 0, 0.0f, &b, 1});
  EXPECT_EQ(view.pixels_marked, 2u);
  EXPECT_EQ(view.image.at(2, 0), view.image.at(1, 1));  // both differing pixels look alike
  EXPECT_NE(view.image.at(2, 0), view.image.at(0, 0));  // and unlike an agreeing one
  b.width = 4;
  EXPECT_EQ(make_view(a, {ViewMode::diff, "", 0, 0.0f, &b, 1}).pixels_marked, 0u);
}

TEST(GuiViews, HeatViewUsesTheSharedScale) {
  PaneOutput a;
  a.width = 2;
  a.height = 1;
  a.layers.push_back({"depth complexity", {1, 2}});
  const View own = make_view(a, {ViewMode::heat, "", 0, 0.0f, nullptr, 1});
  const View shared = make_view(a, {ViewMode::heat, "depth complexity", 4, 0.0f, nullptr, 1});
  EXPECT_EQ(own.image.at(1, 0), Rgb8(255, 255, 255)) << "2 is its own maximum";
  EXPECT_NE(shared.image.at(1, 0), own.image.at(1, 0)) << "2 of 4 is not the top of the ramp";
  EXPECT_EQ(view_mode_from_string("heat"), ViewMode::heat);
  EXPECT_FALSE(view_mode_from_string("nope").has_value());
}

TEST(GuiSummary, HighlightsTheLowestValueOnlyWhenValuesDiffer) {
  EXPECT_EQ(lowest_values({3.0, 1.0, 2.0}), (std::vector<bool>{false, true, false}));
  EXPECT_EQ(lowest_values({1.0, 1.0, 2.0}), (std::vector<bool>{true, true, false}));
  EXPECT_EQ(lowest_values({2.0, 2.0}), (std::vector<bool>{false, false}));
  EXPECT_EQ(lowest_values({std::nullopt, 5.0}), (std::vector<bool>{false, false}));
  EXPECT_EQ(lowest_values({std::nullopt, 5.0, 4.0}), (std::vector<bool>{false, false, true}));
}

TEST(GuiSummary, RowsCoverTimeErrorAndEveryPanesCounters) {
  PaneOutput a, b;
  a.time.median_ms = 2.0;
  b.time.median_ms = 1.0;
  a.counters.set("visibility/swaps", 4);
  b.counters.set("visibility/windows", 9);
  const std::vector<SummaryRow> rows = summary_rows({&a, &b});
  ASSERT_EQ(rows.size(), 4u);
  EXPECT_EQ(rows[0].best, (std::vector<bool>{false, true}));
  EXPECT_EQ(rows[2].name, "visibility/swaps");
  EXPECT_FALSE(rows[2].values[1].has_value());
  EXPECT_EQ(rows[3].values[1], 9.0);
}

TEST(GuiSummary, LabelsLeaveOutTheStagesEveryPaneShares) {
  PaneOutput a, b, c;
  a.label = "flat / illumination phong";
  b.label = "gouraud / illumination phong";
  c.label = "phong / illumination phong / filter ewa";
  EXPECT_EQ(distinguishing_labels({&a, &b, &c}),
            (std::vector<std::string>{"flat", "gouraud", "phong / filter ewa"}));
  a.label = "zbuffer:depth-format=fixed16";
  b.label = "painter / shading phong";
  EXPECT_EQ(distinguishing_labels({&a, &b, nullptr}),
            (std::vector<std::string>{"zbuffer fixed16", "painter / shading phong", "-"}));
  EXPECT_EQ(distinguishing_labels({&c}),
            (std::vector<std::string>{"phong / illumination phong / filter ewa"}))
      << "one pane keeps its whole label";
}

TEST(GuiScatter, ParetoFrontKeepsOnlyPointsNothingElseBeatsOnBothAxes) {
  const std::vector<ScatterPoint> points = {{"slow exact", "s", 10.0, 0.0, false, {}},
                                            {"fast rough", "s", 1.0, 0.2, false, {}},
                                            {"dominated", "s", 5.0, 0.3, false, {}},
                                            {"middle", "s", 3.0, 0.05, false, {}},
                                            {"same time, worse", "s", 3.0, 0.1, false, {}}};
  EXPECT_EQ(pareto_front(points), (std::vector<std::size_t>{1, 3, 0}));
}

TEST(GuiScatter, ParetoFrontOfAMeasureWhereHigherIsBetterKeepsTheHighest) {
  // PSNR in dB: the slow one is exact (infinite), the fast one the worst.
  const std::vector<ScatterPoint> points = {
      {"slow exact", "s", 10.0, std::numeric_limits<double>::infinity(), false, {}},
      {"fast rough", "s", 1.0, 20.0, false, {}},
      {"dominated", "s", 5.0, 18.0, false, {}},
      {"middle", "s", 3.0, 35.0, false, {}},
      {"same time, worse", "s", 3.0, 30.0, false, {}}};
  EXPECT_EQ(pareto_front(points, true), (std::vector<std::size_t>{1, 3, 0}));
  EXPECT_EQ(pareto_front(points), (std::vector<std::size_t>{1, 2}))
      << "read as an error, the lowest PSNR would look best";
}

TEST(GuiScatter, LoadsTheRowsThatRanFromBenchJson) {
  BenchRow ran;
  ran.scene = "scenes/default.json";
  ran.label = "zbuffer:depth-format=fixed16";
  ran.ran = true;
  ran.time.median_ms = 1.5;
  ran.fraction = 0.25;
  BenchRow skipped = ran;
  skipped.ran = false;
  skipped.skipped = "budget";
  const fs::path path = fs::temp_directory_path() / "cgw_gui_bench.json";
  std::ofstream(path) << bench_json({ran, skipped}).dump();
  const std::vector<ScatterPoint> points = load_bench_points(path);
  ASSERT_EQ(points.size(), 1u);
  EXPECT_EQ(points[0].label, ran.label);
  EXPECT_EQ(points[0].scene, ran.scene);
  EXPECT_DOUBLE_EQ(points[0].time_ms, 1.5);
  EXPECT_DOUBLE_EQ(points[0].error, 0.25);
  EXPECT_TRUE(points[0].counters.all().empty());
  EXPECT_TRUE(points[0].from_bench);
  std::ofstream(path) << "{\"not\": 1}";
  EXPECT_THROW(load_bench_points(path), std::runtime_error);
  fs::remove(path);
}

TEST(GuiProbePin, AClickPinsThePixelUntilItIsClickedAgain) {
  ProbePin pin;
  EXPECT_EQ(pin.probed({5, 6}), std::make_pair(5, 6));  // unpinned: the mouse's pixel
  pin.click({10, 20});
  EXPECT_EQ(pin.probed({5, 6}), std::make_pair(10, 20));    // the mouse moves on, the probe stays
  EXPECT_EQ(pin.probed({-1, -1}), std::make_pair(10, 20));  // and off the image too
  pin.click({30, 40});                                      // another pixel: the pin moves
  EXPECT_EQ(pin.probed({5, 6}), std::make_pair(30, 40));
  pin.click({30, 40});  // the pinned one again: it lets go
  EXPECT_FALSE(pin.pinned());
  EXPECT_EQ(pin.probed({5, 6}), std::make_pair(5, 6));
}

TEST(GuiCamera, OrbitKeepsTheDistanceAndTurnsByTheAngleAsked) {
  Camera c;
  c.eye = {0, 0, 5};
  c.target = {0, 0, 0};
  const Camera yawed = orbit(c, glm::radians(90.0), 0.0);
  EXPECT_NEAR(glm::length(yawed.eye - yawed.target), 5.0, 1e-9);
  EXPECT_NEAR(yawed.eye.x, 5.0, 1e-9);  // a quarter turn about +y takes +z to +x
  const Camera pitched = orbit(c, 0.0, glm::radians(30.0));
  EXPECT_NEAR(glm::length(pitched.eye), 5.0, 1e-9);
  EXPECT_NEAR(pitched.eye.y, 5.0 * std::sin(glm::radians(30.0)), 1e-9);  // up, towards the pole
  const Camera over = orbit(c, 0.0, glm::radians(120.0));
  EXPECT_LT(glm::length(glm::cross(glm::normalize(over.eye), c.up)), 1.0);
  EXPECT_GT(glm::length(glm::cross(glm::normalize(over.eye), c.up)), 0.0)
      << "stops short of the pole";
}

TEST(GuiCamera, PanMovesEyeAndTargetTogetherAndDollyApproaches) {
  Camera c;
  const Camera panned = pan(c, 0.5, 0.0);
  EXPECT_GT(panned.target.x, 0.0);
  EXPECT_NEAR(glm::length((panned.eye - panned.target) - (c.eye - c.target)), 0.0, 1e-12);
  const Camera closer = dolly(c, 0.2);
  EXPECT_NEAR(glm::length(closer.eye - closer.target), 0.8 * glm::length(c.eye - c.target), 1e-12);
  EXPECT_TRUE(same_camera(c, c));
  EXPECT_FALSE(same_camera(c, closer));
}

TEST(GuiTracePlayer, AdvancesAtItsSpeedAndPausesOnTheLastStep) {
  TracePlayer p;
  p.reset(100);
  p.steps_per_second = 10.0;
  p.advance(1.0);
  EXPECT_EQ(p.step(), 0u) << "paused until played";
  p.play();
  p.advance(0.25);
  p.advance(0.25);
  EXPECT_EQ(p.step(), 5u) << "fractions of a step carry over";
  p.advance(100.0);
  EXPECT_EQ(p.step(), 99u);
  EXPECT_FALSE(p.playing());
  p.set_step(1000);
  EXPECT_EQ(p.step(), 99u);
}

TEST(GuiTrace, WarnockLevelLayerHoldsEachDecidingWindowsLevel) {
  const Scene scene = load_scene(kScenes / "default.json");
  const auto out = run_spec("warnock", scene, new_scene_version());
  ASSERT_TRUE(out->trace && !out->trace->truncated());
  const PixelLayer* level = find_layer(*out, "subdivision level");
  ASSERT_NE(level, nullptr);
  std::size_t leaves = 0;
  for (const auto& e : out->trace->events()) {
    if (e.value("rule", "") == "subdivide") continue;
    ++leaves;
    const int x = e["x0"], y = e["y0"];  // leaves do not overlap: the corner is decided here
    EXPECT_EQ(level->values[std::size_t(y) * out->width + x], e["level"].get<std::uint32_t>() + 1u)
        << e.dump();
  }
  EXPECT_GT(leaves, 10u);
}

TEST(GuiTrace, ScanlineStepOfARowIsThatRowsActiveEdgeTable) {
  const Scene scene = load_scene(kScenes / "default.json");
  const auto out = run_spec("scanline-zbuffer", scene, new_scene_version());
  const int row = scene.image.height / 2;
  const auto step = out->step_for_row(row);
  ASSERT_TRUE(step.has_value());
  const auto& e = out->trace->events()[*step];
  EXPECT_EQ(e["step"], "scanline");
  EXPECT_EQ(e["y"], row);
  EXPECT_FALSE(e["active_edges"].empty());
  EXPECT_FALSE(out->step_for_row(-1).has_value());
}

// Runs that take a moment, to see the worker drop a replaced batch.
std::shared_ptr<const PaneOutput> slow_run(const PaneJob& job, const std::atomic<bool>&) {
  std::this_thread::sleep_for(std::chrono::milliseconds(50));
  auto out = std::make_shared<PaneOutput>();
  out->label = job.request.algorithm;
  return out;
}

TEST(GuiBackgroundRunner, ANewBatchReplacesTheRunningOneAfterItsCurrentJob) {
  BackgroundRunner runner(slow_run);
  const auto batch = [&](const std::string& tag) {
    std::vector<PaneJob> jobs;
    for (int k = 0; k < 4; ++k)
      jobs.push_back({k, 0, nullptr, Scene{}, {tag, {}, 0, 1, false, 0}, tag});
    return jobs;
  };
  runner.start(batch("old"));
  std::this_thread::sleep_for(std::chrono::milliseconds(20));
  EXPECT_TRUE(runner.status().busy);
  runner.start(batch("new"));
  runner.wait_idle();
  const std::vector<PaneResult> results = runner.take_finished();
  // The old batch's job that was running (if the worker had picked it up) is delivered first;
  // the rest of that batch is skipped.
  ASSERT_GE(results.size(), 4u);
  ASSERT_LE(results.size(), 5u);
  const std::size_t old = results.size() - 4;
  for (std::size_t k = 0; k < results.size(); ++k)
    EXPECT_EQ(results[k].output->label, k < old ? "old" : "new");
  EXPECT_FALSE(runner.status().busy);
}

TEST(GuiBackgroundRunner, CancelStopsBeforeTheNextJob) {
  BackgroundRunner runner(slow_run);
  std::vector<PaneJob> jobs;
  for (int k = 0; k < 20; ++k)
    jobs.push_back({k, 0, nullptr, Scene{}, {"wait", {}, 0, 1, false, 0}, "wait"});
  const auto start = std::chrono::steady_clock::now();
  runner.start(std::move(jobs));
  std::this_thread::sleep_for(std::chrono::milliseconds(20));
  runner.cancel();
  runner.wait_idle();
  EXPECT_LT(std::chrono::steady_clock::now() - start, std::chrono::milliseconds(500))
      << "20 jobs take 1 s";
}

TEST(GuiBackgroundRunner, CancellingAQueuedBatchLeavesTheRunnerIdle) {
  BackgroundRunner runner(slow_run);
  for (int attempt = 0; attempt < 20; ++attempt) {  // sometimes before the worker picks it up
    runner.start({{0, 0, nullptr, Scene{}, {"wait", {}, 0, 1, false, 0}, "wait"}});
    runner.cancel();
    const auto deadline = std::chrono::steady_clock::now() + std::chrono::seconds(2);
    while (runner.status().busy && std::chrono::steady_clock::now() < deadline) {
      std::this_thread::sleep_for(std::chrono::milliseconds(1));
    }
    ASSERT_FALSE(runner.status().busy) << "attempt " << attempt;
  }
}

void write_text(const fs::path& path, const std::string& text) { std::ofstream(path) << text; }

TEST(GuiApp, ShowsAnErrorInTheSceneFileAndReloadsWhenTheFileChanges) {
  const fs::path dir = fs::temp_directory_path() / "cgw_gui_reload";
  fs::create_directories(dir);
  const fs::path file = dir / "scene.json";
  const std::string good = R"({"image": {"width": 32, "height": 24},
    "polygons": [{"vertices": [[-1, -1, 0], [1, -1, 0], [0, 1, 0]]}]})";
  write_text(file, good);
  HeadlessCanvas canvas(640, 480);
  GuiOptions options;
  options.scene = file;
  options.panes = {"zbuffer"};
  WorkbenchApp app(options, canvas.gl());
  app.wait_for_results();
  ASSERT_TRUE(app.scene_error().empty()) << app.scene_error();
  ASSERT_TRUE(app.pane(0).output);
  canvas.draw(app);

  write_text(file, "{\"polygons\": [ {\"vertices\": 3} ]}");
  fs::last_write_time(file, fs::last_write_time(file) + std::chrono::seconds(2));
  std::this_thread::sleep_for(std::chrono::milliseconds(600));  // past the poll interval
  canvas.draw(app);
  EXPECT_NE(app.scene_error().find("scene.json"), std::string::npos) << app.scene_error();
  EXPECT_TRUE(app.pane(0).output) << "the last good result stays";

  write_text(file, good);
  fs::last_write_time(file, fs::last_write_time(file) + std::chrono::seconds(4));
  std::this_thread::sleep_for(std::chrono::milliseconds(600));
  canvas.draw(app);
  EXPECT_TRUE(app.scene_error().empty()) << app.scene_error();
  app.wait_for_results();
  EXPECT_TRUE(app.results_ready());
  fs::remove_all(dir);
}

TEST(GuiApp, DraggingOnAnImageOrbitsTheSharedCameraAndRerunsEveryPane) {
  HeadlessCanvas canvas(900, 700);
  GuiOptions options;
  options.scene = kScenes / "default.json";
  options.panes = {"zbuffer", "painter"};
  WorkbenchApp app(options, canvas.gl());
  app.wait_for_results();
  canvas.draw(app);
  const std::shared_ptr<const PaneOutput> before = app.pane(0).output;
  ImGuiIO& io = ImGui::GetIO();
  bool on_image = false;
  for (float y = 40.0f; y < 650.0f && !on_image; y += 8.0f) {  // down the first pane to its image
    io.MousePos = {120.0f, y};
    canvas.draw(app);
    on_image = app.hovered_pixel().first >= 0;
  }
  ASSERT_TRUE(on_image);
  const Camera camera = app.shared_camera();
  io.MouseDown[0] = true;
  canvas.draw(app);
  for (int k = 0; k < 3; ++k) {
    io.MousePos.x += 30.0f;
    canvas.draw(app);
  }
  io.MouseDown[0] = false;
  canvas.draw(app);
  ASSERT_FALSE(same_camera(camera, app.shared_camera()));
  EXPECT_NEAR(glm::length(app.shared_camera().eye - app.shared_camera().target),
              glm::length(camera.eye - camera.target), 1e-9);
  app.wait_for_results();
  ASSERT_TRUE(app.pane(0).output && app.pane(1).output);
  EXPECT_NE(app.pane(0).output->identity, before->identity) << "the view turned";
  EXPECT_EQ(app.pane(0).output->identity, app.pane(1).output->identity)
      << "both panes use the one camera";
}

TEST(GuiApp, ImageSizeOverridesTheScenesForEveryPane) {
  HeadlessCanvas canvas(640, 480);
  GuiOptions options;
  options.scene = kScenes / "default.json";
  options.panes = {"zbuffer", "visibility/warnock"};
  options.image_size = std::pair{64, 48};
  WorkbenchApp app(options, canvas.gl());
  app.wait_for_results();
  for (int k = 0; k < app.pane_count(); ++k) {
    ASSERT_TRUE(app.pane(k).output);
    EXPECT_EQ(app.pane(k).output->width, 64);
    EXPECT_EQ(app.pane(k).output->height, 48);
    EXPECT_EQ(app.pane(k).output->image.pixels.size(), 64u * 48u);
  }
  EXPECT_EQ(app.pane(1).output->label, "warnock");
}

TEST(GuiApp, PanesVaryingTheShadingStageDifferOnlyThere) {
  HeadlessCanvas canvas(900, 600);
  GuiOptions options;
  options.scene = kScenes / "shading_spheres.json";
  options.vary = Stage::shading;
  options.panes = {"flat", "gouraud", "phong"};
  options.recipe.set(Stage::illumination, "phong");
  options.repeat = 1;
  WorkbenchApp app(options, canvas.gl());
  app.wait_for_results();
  ASSERT_EQ(app.pane_count(), 3);
  for (int k = 0; k < 3; ++k) {
    const PaneOutput& out = *app.pane(k).output;
    ASSERT_TRUE(out.failure.empty()) << out.failure;
    EXPECT_EQ(out.family, find_pane_family("shading"));
    EXPECT_EQ(out.recipe.illumination.name, "phong");
    EXPECT_EQ(out.recipe.shading.name, options.panes[std::size_t(k)]);
    EXPECT_EQ(out.frame->visibility.frame.ids, app.pane(0).output->frame->visibility.frame.ids);
    for (int j = 0; j < k; ++j) {
      EXPECT_NE(out.image.pixels, app.pane(j).output->image.pixels) << k << " and " << j;
    }
  }
  canvas.draw(app);
}

TEST(GuiApp, EditingALightRerunsEveryPaneUnderTheNewLight) {
  HeadlessCanvas canvas(900, 600);
  GuiOptions options;
  options.scene = kScenes / "shading_spheres.json";
  options.panes = {"shading/phong", "zbuffer"};
  options.recipe.set(Stage::shading, "gouraud");
  options.repeat = 1;
  options.light_editor = true;
  WorkbenchApp app(options, canvas.gl());
  app.wait_for_results();
  canvas.draw(app);  // the editor drawn with the panes
  const auto before = app.pane(0).output;
  const auto before_ids = app.pane(1).output;
  ASSERT_TRUE(app.scene());
  std::vector<Light> lights = app.scene()->lights;
  ASSERT_FALSE(lights.empty());
  lights[0].intensity *= 0.25;
  lights[0].c1 = 0.3;
  app.set_lighting(lights, glm::dvec3(0.4));
  EXPECT_FALSE(app.results_ready());
  app.wait_for_results();
  const auto after = app.pane(0).output;
  ASSERT_NE(after, before);
  EXPECT_NE(after->image.pixels, before->image.pixels);
  EXPECT_NE(app.pane(1).output->image.pixels, before_ids->image.pixels)
      << "every pane is lit by the scene's lights";
  EXPECT_EQ(after->scene->lights[0].c1, 0.3);
  EXPECT_EQ(after->scene->ambient, glm::dvec3(0.4));
  EXPECT_NE(after->reference_frame, before->reference_frame) << "the exact reference is lit anew";
  EXPECT_EQ(app.pane(1).output->identity, before_ids->identity)
      << "the ids do not depend on the lights";
  canvas.draw(app);
}

// The tooltip ImGui shows this frame, if any.
const ImGuiWindow* visible_tooltip() {
  for (const ImGuiWindow* w : GImGui->Windows) {
    if ((w->Flags & ImGuiWindowFlags_Tooltip) != 0 && w->Active) return w;
  }
  return nullptr;
}

TEST(GuiScatter, HoveringAPointShowsItsNumbers) {
  HeadlessCanvas canvas(480, 320);
  ScatterPoint point;
  point.label = "zbuffer";
  point.scene = "default.json";
  point.time_ms = 2.5;
  point.error = 0.004;
  const std::vector<ScatterPoint> points{point};
  const auto plot = [&] {
    ImGui::SetNextWindowPos({0.0f, 0.0f});
    ImGui::SetNextWindowSize({480.0f, 320.0f});
    ImGui::Begin("plot", nullptr, ImGuiWindowFlags_NoDecoration);
    draw_scatter_plot(points, ImGui::GetContentRegionAvail());
    ImGui::End();
  };
  // Where the point is: the pixels of its colour.
  const Image8 image = canvas.draw(plot);
  double sx = 0.0, sy = 0.0, n = 0.0;
  for (int y = 0; y < image.height; ++y) {
    for (int x = 0; x < image.width; ++x) {
      const Rgb8 c = image.at(x, y);
      if (c.r == 255 && c.g == 200 && c.b == 40) sx += x, sy += y, n += 1.0;
    }
  }
  ASSERT_GT(n, 10.0) << "the point and its label are drawn";
  ImGuiIO& io = ImGui::GetIO();
  bool shown = false;
  // The point is the disc left of its label: its label (the colour right of the middle, well
  // away from the disc) shows the numbers as well.
  for (int y = 0; y < image.height && !shown; ++y) {
    for (int x = 0; x < image.width && !shown; ++x) {
      const Rgb8 c = image.at(x, y);
      if (!(c.r == 255 && c.g == 200 && c.b == 40) || x < sx / n + 20.0) continue;
      io.MousePos = {float(x), float(y)};
      canvas.draw(plot);
      canvas.draw(plot);
      shown = visible_tooltip() != nullptr;
    }
  }
  EXPECT_TRUE(shown) << "a tooltip with the point's numbers, on hovering its label";
}

TEST(GuiApp, HoveringAPaneOnThePlotShowsItsNumbers) {
  HeadlessCanvas canvas(1280, 800);
  GuiOptions options;
  options.scene = kScenes / "default.json";
  options.panes = {"zbuffer", "painter"};
  options.repeat = 1;
  WorkbenchApp app(options, canvas.gl());
  app.wait_for_results();
  canvas.draw(app);
  const Image8 image = canvas.draw(app);
  ImGuiIO& io = ImGui::GetIO();
  bool shown = false;
  int tried = 0;
  // The panes' points (and labels) in the plot's colour, in the window's bottom right.
  for (int y = image.height / 2; y < image.height && !shown && tried < 400; ++y) {
    for (int x = image.width / 2; x < image.width && !shown && tried < 400; ++x) {
      const Rgb8 c = image.at(x, y);
      if (!(c.r == 255 && c.g == 200 && c.b == 40)) continue;
      ++tried;
      io.MousePos = {float(x), float(y)};
      canvas.draw(app);
      canvas.draw(app);
      const ImGuiWindow* tooltip = visible_tooltip();
      shown = tooltip != nullptr;
    }
  }
  EXPECT_GT(tried, 0) << "the panes' points are drawn";
  EXPECT_TRUE(shown) << "a tooltip with a point's numbers";
}

TEST(GuiApp, TheScenesLongDescriptionIsWrappedInItsTooltip) {
  HeadlessCanvas canvas(1280, 800);
  GuiOptions options;
  options.scene = kScenes / "painter_cycle.json";
  options.panes = {"painter"};
  WorkbenchApp app(options, canvas.gl());
  app.wait_for_results();
  ASSERT_GT(app.scene()->description.size(), 400u);
  canvas.draw(app);
  ImGuiIO& io = ImGui::GetIO();
  const ImGuiWindow* tooltip = nullptr;
  for (float x = 12.0f; x < 200.0f && tooltip == nullptr; x += 20.0f) {  // the scene picker
    io.MousePos = {x, 14.0f};
    canvas.draw(app);
    canvas.draw(app);
    tooltip = visible_tooltip();
  }
  ASSERT_NE(tooltip, nullptr) << "hovering the scene picker shows the scene's description";
  EXPECT_LT(tooltip->Size.x, 640.0f) << "wrapped, not one line across the window";
  EXPECT_GT(tooltip->Size.y, 4.0f * ImGui::GetTextLineHeight()) << "on several lines";
}

TEST(GuiApp, RejectsMoreThanFourPanes) {
  HeadlessCanvas canvas(64, 64);
  GuiOptions options;
  options.scene = kScenes / "default.json";
  options.panes = {"zbuffer", "zbuffer", "zbuffer", "zbuffer", "zbuffer"};
  EXPECT_THROW(WorkbenchApp(options, canvas.gl()), UsageError);
}

}  // namespace
