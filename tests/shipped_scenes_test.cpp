// Every shipped scene: every exact visibility algorithm gives the reference's id buffer, and
// each hard-case scene shows the behaviour it was built to show.
#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>

#include "measure/visibility_experiment.h"
#include "pipeline/depth_complexity.h"
#include "pipeline/screen_scene.h"
#include "scene/scene_loader.h"

namespace cgw {
namespace {

const std::filesystem::path kScenes = std::filesystem::path(CGW_SOURCE_DIR) / "scenes";

std::vector<std::filesystem::path> shipped_scenes() {
  std::vector<std::filesystem::path> out;
  for (const auto& entry : std::filesystem::directory_iterator(kScenes)) {
    if (entry.path().extension() == ".json") out.push_back(entry.path());
  }
  std::sort(out.begin(), out.end());
  return out;
}

VisibilityExperiment run_all(const Scene& scene) {
  return run_visibility_experiment(build_screen_scene(scene), select_visibility_algorithms("all"),
                                   {}, 1);
}

const VisibilityResult& result_of(const VisibilityExperiment& e, const std::string& name) {
  for (const VisibilityResult& r : e.results) {
    if (r.run.algorithm == name) return r;
  }
  throw std::runtime_error("no result for " + name);
}

std::uint32_t max_complexity(const VisibilityFrame& f) {
  return *std::max_element(f.depth_complexity.begin(), f.depth_complexity.end());
}

TEST(ShippedScenes, ThereAreScenesToTest) { EXPECT_GE(shipped_scenes().size(), 6u); }

// The depth-precision scenes are built to make low-precision depth fail: there only exact
// algorithms owe the reference's ids (depth_format_test.cpp measures the others).
bool is_precision_demo(const std::filesystem::path& scene) {
  return scene.filename().string().rfind("depth_precision_", 0) == 0;
}

TEST(ShippedScenes, EveryAlgorithmMatchesTheReferenceIdBufferOnEveryScene) {
  for (const auto& path : shipped_scenes()) {
    const VisibilityExperiment e = run_all(load_scene(path));
    for (const VisibilityResult& r : e.results) {
      const VisibilityAlgorithmInfo& info = VisibilityRegistry::instance().get(r.run.algorithm);
      if (info.independent_peer) continue;  // gl_peer_test.cpp measures its differences
      const bool owed = info.exact || !is_precision_demo(path);
      if (owed) {
        EXPECT_EQ(r.error.pixels_differing, 0u) << r.run.algorithm << " on " << path.filename();
      }
    }
  }
}

// Depth complexity means one thing for every algorithm: the polygons whose area contains the
// pixel centre. Brute-force ray casting counts every hit, so its image is the oracle; the shared
// count (pipeline/depth_complexity.h) is held to it too. `gl` counts with GL's own fill rule.
TEST(ShippedScenes, EveryAlgorithmGivesTheReferencesDepthComplexityImageOnEveryScene) {
  for (const auto& path : shipped_scenes()) {
    const Scene scene = load_scene(path);
    const VisibilityExperiment e = run_all(scene);
    const VisibilityFrame& reference = result_of(e, "raycast").run.frame;
    // Pixels whose count differs (every pixel, when the sizes differ).
    const auto differing = [&](const std::vector<std::uint32_t>& image) {
      const std::vector<std::uint32_t>& truth = reference.depth_complexity;
      if (image.size() != truth.size()) return truth.size();
      std::size_t n = 0;
      for (std::size_t k = 0; k < image.size(); ++k) n += image[k] != truth[k];
      return n;
    };
    EXPECT_EQ(differing(count_depth_complexity(build_screen_scene(scene))), 0u)
        << "the shared count on " << path.filename();
    for (const VisibilityResult& r : e.results) {
      if (VisibilityRegistry::instance().get(r.run.algorithm).independent_peer) continue;
      EXPECT_EQ(differing(r.run.frame.depth_complexity), 0u)
          << r.run.algorithm << " on " << path.filename();
    }
  }
}

TEST(ShippedScenes, DiagonalSplitCoversTwentyFivePixelsNoneTwice) {
  const VisibilityExperiment e = run_all(load_scene(kScenes / "diagonal_split.json"));
  for (const VisibilityResult& r : e.results) {
    EXPECT_EQ(r.run.frame.counters.get("visibility/pixels_covered"), 25.0) << r.run.algorithm;
    EXPECT_EQ(max_complexity(r.run.frame), 1u) << r.run.algorithm;
  }
  EXPECT_EQ(result_of(e, "zbuffer").run.frame.counters.get("visibility/fragments"), 25.0);
}

TEST(ShippedScenes, TriangleFanWritesEveryCoveredPixelExactlyOnce) {
  const VisibilityExperiment e = run_all(load_scene(kScenes / "triangle_fan.json"));
  const VisibilityFrame& z = result_of(e, "zbuffer").run.frame;
  EXPECT_EQ(max_complexity(z), 1u);
  EXPECT_EQ(z.counters.get("visibility/fragments"), z.counters.get("visibility/pixels_covered"));
  EXPECT_EQ(z.counters.get("visibility/depth_writes"), z.counters.get("visibility/fragments"));
  EXPECT_GT(z.counters.get("visibility/pixels_covered"), 400.0);
}

TEST(ShippedScenes, NearPlaneCrossingIsClippedAndStillMatches) {
  const Scene scene = load_scene(kScenes / "near_plane_crossing.json");
  const ScreenScene screen = build_screen_scene(scene);
  EXPECT_GE(screen.counts.polygons_clipped, 3u);
  for (const ScreenPolygon& p : screen.polygons) {
    for (const glm::dvec3& v : p.window) {
      EXPECT_GE(v.z, -1e-9) << "polygon " << p.id << " has a vertex in front of the near plane";
    }
  }
  const VisibilityExperiment e = run_all(scene);
  // The sign is cut by the near plane; the part in front of it is still drawn.
  const VisibilityFrame& ref = e.reference;
  EXPECT_GT(std::count(ref.ids.begin(), ref.ids.end(), 3u), 100);
}

TEST(ShippedScenes, HugeCoordinatesGiveTheSameIdsAsTheSceneAtTheOrigin) {
  const VisibilityExperiment near_origin = run_all(load_scene(kScenes / "default.json"));
  const VisibilityExperiment far_away = run_all(load_scene(kScenes / "huge_coordinates.json"));
  const IdDifference d = compare_ids(far_away.reference, near_origin.reference);
  EXPECT_EQ(d.pixels_differing, 0u);
}

TEST(ShippedScenes, DefaultSceneShowsEveryPolygonGroup) {
  const Scene scene = load_scene(kScenes / "default.json");
  const VisibilityExperiment e = run_all(scene);
  // Each of the 8 named polygons and some faces of the mesh are visible somewhere.
  for (PolygonId id = 1; id <= 8; ++id) {
    EXPECT_GT(std::count(e.reference.ids.begin(), e.reference.ids.end(), id), 50) << "id " << id;
  }
  EXPECT_GE(max_complexity(e.reference), 4u) << "the default scene should be deep somewhere";
}

}  // namespace
}  // namespace cgw
