// Traces read by a person: every step every algorithm records on the shipped scenes has words
// (visibility/trace_steps.h) and a drawing (the window's table, gui/pane_output.h); a step no
// table names is said to be one, not passed over; the painter's steps read as the course says
// them; the step-through draws a piece of a split, not its whole polygon, and the splitting line;
// Warnock's replay builds the image window by window; the z-buffer's depth writes per pixel do
// not depend on how many steps the trace keeps.
#include "visibility/trace_steps.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>
#include <set>

#include "frame/pane_model.h"
#include "geometry/polygon_area.h"
#include "gui/pane_output.h"
#include "scene/scene_loader.h"
#include "visibility/registry.h"
#include "visibility/run.h"

namespace cgw {
namespace {

namespace fs = std::filesystem;
const fs::path kScenes = fs::path(CGW_SOURCE_DIR) / "scenes";
// Small enough for every algorithm on every scene in a few seconds, large enough for each of
// their steps to happen.
constexpr int kTestWidth = 96, kTestHeight = 72;
constexpr std::size_t kEnoughSteps = 2'000'000;

std::vector<fs::path> shipped_scenes() {
  std::vector<fs::path> out;
  for (const auto& entry : fs::directory_iterator(kScenes)) {
    if (entry.path().extension() == ".json") out.push_back(entry.path());
  }
  std::sort(out.begin(), out.end());
  return out;
}

std::shared_ptr<const PaneOutput> run_pane_of(const std::string& algorithm, const Scene& scene,
                                              std::size_t trace_limit = kEnoughSteps) {
  PaneRequest request;
  request.algorithm = algorithm;
  request.scene_version = new_scene_version();
  request.trace_limit = trace_limit;
  const std::atomic<bool> cancel{false};
  auto out = run_pane(scene, *find_pane_family("visibility"), request, cancel);
  if (!out || !out->failure.empty()) throw std::runtime_error(algorithm + " failed");
  return out;
}

double twice_area(const std::vector<glm::dvec2>& p) { return std::abs(twice_signed_area(p)); }

TEST(TraceSteps, EveryStepOfEveryAlgorithmOnTheShippedScenesHasWordsAndADrawing) {
  std::set<std::string> seen;
  for (const VisibilityAlgorithmInfo& info : VisibilityRegistry::instance().all()) {
    std::set<std::string> steps;
    for (const fs::path& path : shipped_scenes()) {
      Scene scene = load_scene(path);
      scene.image.width = kTestWidth;
      scene.image.height = kTestHeight;
      Trace trace(kEnoughSteps);
      try {
        run_visibility(info, {}, build_screen_scene(scene), 1, &trace);
      } catch (const AlgorithmError&) {
        continue;  // a limit of this algorithm on this scene: no steps to read
      }
      for (const auto& e : trace.events()) steps.insert(e.value("step", std::string()));
    }
    const auto* words = trace_step_describers(info.name);
    for (const std::string& step : steps) {
      seen.insert(info.name + "/" + step);
      ASSERT_NE(words, nullptr) << info.name << " records steps but has no table of words";
      EXPECT_TRUE(std::any_of(words->begin(), words->end(),
                              [&](const TraceStepDescriber& d) { return d.step == step; }))
          << info.name << "'s step '" << step << "' has no words";
      EXPECT_TRUE(gui::has_step_drawer(info.name, step))
          << info.name << "'s step '" << step << "' has no drawing";
    }
  }
  // The run above did see the algorithms' steps (names as visibility/*.cpp record them).
  for (const char* step : {"painter/split", "painter/order", "warnock/window", "zbuffer/fragment",
                           "scanline/interval", "scanline-zbuffer/scanline", "raycast/ray"}) {
    EXPECT_EQ(seen.count(step), 1u) << step;
  }
}

TEST(TraceSteps, AStepNoTableNamesIsSaidToBeOneInWordsAndOnTheImage) {
  const TraceEvent bogus{{"step", "levitate"}, {"p", 3}};
  const std::string words = describe_trace_step("painter", bogus);
  EXPECT_NE(words.find("levitate"), std::string::npos) << words;
  EXPECT_NE(words.find("no description"), std::string::npos) << words;
  EXPECT_NE(describe_trace_step("no-such-algorithm", bogus).find("levitate"), std::string::npos);

  const Scene scene = load_scene(kScenes / "painter_cycle.json");
  auto out = std::make_shared<PaneOutput>(*run_pane_of("painter", scene));
  Trace trace;
  trace.record(bogus);
  out->trace = trace;
  const gui::TraceDrawing drawing = gui::trace_drawing(*out, 0);
  EXPECT_TRUE(drawing.shapes.empty());
  EXPECT_NE(drawing.note.find("levitate"), std::string::npos) << drawing.note;
}

TEST(TraceSteps, PainterStepsReadAsTheCourseSaysThem) {
  const auto out = run_pane_of("painter", load_scene(kScenes / "painter_cycle.json"));
  const auto& events = out->trace->events();
  std::set<std::string> kinds;
  for (std::size_t k = 0; k < events.size(); ++k) {
    const std::string words = out->describe_step(k);
    EXPECT_EQ(words.rfind("painter: ", 0), 0u) << words;
    EXPECT_EQ(words.find('{'), std::string::npos) << "words, not the record: " << words;
    const std::string kind = events[k]["step"];
    kinds.insert(kind);
    if (kind == "swap") {
      const std::string expected = "painter: swap P=" + events[k]["p"].dump() +
                                   " Q=" + events[k]["q"].dump() + " (test (d) failed";
      EXPECT_EQ(words.rfind(expected, 0), 0u) << words;
    }
    if (kind == "draw" && events[k]["piece"] != 0) {
      EXPECT_NE(words.find("piece " + events[k]["piece"].dump()), std::string::npos) << words;
    }
    if (kind == "split") {
      EXPECT_NE(words.find("by the plane of polygon"), std::string::npos) << words;
    }
  }
  EXPECT_EQ(kinds, (std::set<std::string>{"compare", "swap", "cycle", "split", "draw", "order"}));
}

TEST(TraceSteps, APiecesStepOutlinesThePieceAndTheSplitDrawsTheCuttingLine) {
  const auto out = run_pane_of("painter", load_scene(kScenes / "painter_cycle.json"));
  const auto& events = out->trace->events();
  const auto current_outlines = [&](std::size_t step, ImU32 color) {
    std::vector<std::vector<glm::dvec2>> found;
    for (const gui::TraceShape& s : gui::trace_drawing(*out, step).shapes) {
      if (s.current && s.kind == gui::TraceShape::Kind::outline && s.color == color)
        found.push_back(s.points);
    }
    return found;
  };
  std::size_t split = events.size(), piece_draw = events.size();
  for (std::size_t k = 0; k < events.size(); ++k) {
    if (events[k]["step"] == "split" && split == events.size()) split = k;
    if (events[k]["step"] == "draw" && events[k]["piece"] != 0 && piece_draw == events.size())
      piece_draw = k;
  }
  ASSERT_LT(split, events.size());
  ASSERT_LT(piece_draw, events.size());
  const ImU32 kStepColor = IM_COL32(255, 230, 0, 255);

  // The split: the piece split, and a line where Q's plane cuts it.
  const gui::TraceDrawing at_split = gui::trace_drawing(*out, split);
  const auto line = std::find_if(at_split.shapes.begin(), at_split.shapes.end(), [](const auto& s) {
    return s.current && s.kind == gui::TraceShape::Kind::line;
  });
  ASSERT_NE(line, at_split.shapes.end());
  const auto& by =
      *std::find_if(out->screen->polygons.begin(), out->screen->polygons.end(),
                    [&](const ScreenPolygon& p) { return p.id == events[split]["by"]; });
  const auto& cut =
      *std::find_if(out->screen->polygons.begin(), out->screen->polygons.end(),
                    [&](const ScreenPolygon& p) { return p.id == events[split]["p"]; });
  for (const glm::dvec2& end : line->points) {
    EXPECT_NEAR(by.depth.at(end.x, end.y), cut.depth.at(end.x, end.y), 1e-5);
  }

  // The piece drawn: its own outline, the split's record of it, a part of its polygon's area.
  const auto drawn = current_outlines(piece_draw, kStepColor);
  ASSERT_EQ(drawn.size(), 1u);
  const PolygonId id = events[piece_draw]["id"];
  const auto& poly = *std::find_if(out->screen->polygons.begin(), out->screen->polygons.end(),
                                   [&](const ScreenPolygon& p) { return p.id == id; });
  std::vector<glm::dvec2> whole;
  for (const glm::dvec3& v : poly.window) whole.emplace_back(v.x, v.y);
  EXPECT_LT(twice_area(drawn[0]), 0.9 * twice_area(whole)) << "the piece, not the whole bar";
  EXPECT_GT(twice_area(drawn[0]), 0.0);
}

TEST(TraceSteps, WarnocksReplayBuildsTheImageWindowByWindow) {
  const auto out = run_pane_of("warnock", load_scene(kScenes / "default.json"));
  const std::vector<std::uint32_t> decided = gui::pixel_decision_steps(*out);
  ASSERT_EQ(decided.size(), out->image.pixels.size());
  EXPECT_TRUE(std::none_of(decided.begin(), decided.end(), [](std::uint32_t s) {
    return s == gui::kNotDecided;
  })) << "every pixel is decided by a window of a complete trace";
  const auto same = [&](const Image8& a) {
    std::size_t n = 0;
    for (std::size_t k = 0; k < a.pixels.size(); ++k) {
      const Rgb8 p = a.pixels[k], q = out->image.pixels[k];
      n += p.r == q.r && p.g == q.g && p.b == q.b;
    }
    return n;
  };
  const std::size_t steps = out->trace_steps();
  const std::size_t early = same(gui::image_at_step(out->image, decided, steps / 10));
  const std::size_t later = same(gui::image_at_step(out->image, decided, steps / 2));
  EXPECT_LT(early, later);
  EXPECT_LT(later, out->image.pixels.size());
  EXPECT_EQ(same(gui::image_at_step(out->image, decided, steps - 1)), out->image.pixels.size());
  // Each pixel shows once its window has been decided, not before.
  const Image8 half = gui::image_at_step(out->image, decided, steps / 2);
  const Image8 none = gui::image_at_step(out->image, decided, 0);
  for (std::size_t k = 0; k < decided.size(); k += 97) {
    const Rgb8 expected = decided[k] <= steps / 2 ? out->image.pixels[k] : none.pixels[k];
    EXPECT_EQ(half.pixels[k].g, expected.g) << "pixel " << k;
  }
  EXPECT_TRUE(
      gui::pixel_decision_steps(*run_pane_of("painter", load_scene(kScenes / "default.json")))
          .empty());
}

TEST(TraceSteps, DepthWritesPerPixelDoNotDependOnHowManyStepsTheTraceKeeps) {
  const Scene scene = load_scene(kScenes / "default.json");
  const auto cut = run_pane_of("zbuffer", scene, 1000);
  ASSERT_TRUE(cut->trace->truncated());
  const auto find = [](const PaneOutput& out, const std::string& name) -> const PixelLayer* {
    for (const PixelLayer& l : out.layers) {
      if (l.name == name) return &l;
    }
    return nullptr;
  };
  const PixelLayer* writes = find(*cut, "depth writes");
  ASSERT_NE(writes, nullptr) << "the layer is there with the trace cut at 1000 steps";
  std::uint64_t total = 0;
  for (std::uint32_t v : writes->values) total += v;
  EXPECT_EQ(double(total), cut->counters.get("visibility/depth_writes"));
  // The counts a complete trace gives, on a smaller frame.
  Scene small = scene;
  small.image.width = 120;
  small.image.height = 90;
  const auto whole = run_pane_of("zbuffer", small);
  const auto short_trace = run_pane_of("zbuffer", small, 10);
  ASSERT_FALSE(whole->trace->truncated());
  std::vector<std::uint32_t> from_steps(whole->image.pixels.size(), 0);
  for (const auto& e : whole->trace->events()) {
    if (e["written"])
      ++from_steps[std::size_t(e["y"].get<int>()) * 120 + e["x"].get<std::size_t>()];
  }
  EXPECT_EQ(find(*short_trace, "depth writes")->values, from_steps);
  // Warnock's subdivision level needs the whole trace: the window says why it is missing.
  const auto warnock = run_pane_of("warnock", scene, 100);
  EXPECT_EQ(find(*warnock, "subdivision level"), nullptr);
  EXPECT_NE(warnock->layers_note.find("subdivision level"), std::string::npos)
      << warnock->layers_note;
}

}  // namespace
}  // namespace cgw
