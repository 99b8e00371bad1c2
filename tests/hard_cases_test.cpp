// Hard cases of the shared sampling rule on meshes: no cracks, no pixel drawn twice.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <filesystem>

#include "measure/visibility_experiment.h"
#include "scene/scene_loader.h"

namespace cgw {
namespace {

const std::filesystem::path kScenes = std::filesystem::path(CGW_SOURCE_DIR) / "scenes";

struct Coverage {
  double covered = 0;
  std::uint32_t max_complexity = 0;
};

Coverage coverage(const Scene& scene, const std::string& algorithm) {
  const VisibilityRun run =
      run_visibility(VisibilityRegistry::instance().get(algorithm), {}, build_screen_scene(scene));
  return {run.frame.counters.get("visibility/pixels_covered"),
          *std::max_element(run.frame.depth_complexity.begin(), run.frame.depth_complexity.end())};
}

Scene with_polygons(const Scene& scene, std::vector<Polygon> polygons) {
  Scene out = scene;
  for (std::size_t k = 0; k < polygons.size(); ++k) polygons[k].id = static_cast<PolygonId>(k + 1);
  out.polygons = std::move(polygons);
  return out;
}

TEST(HardCases, MeshWithoutTJunctionsCoversItsOutlineOnceWithNoCrack) {
  const Scene mesh = load_scene(kScenes / "mesh_no_cracks.json");
  ASSERT_EQ(mesh.polygons.size(), 216u);
  // Seen from straight above the terrain's projection is its outline rectangle.
  double x0 = 1e9, x1 = -1e9, z0 = 1e9, z1 = -1e9;
  for (const Polygon& p : mesh.polygons) {
    for (const glm::dvec3& v : p.vertices) {
      x0 = std::min(x0, v.x), x1 = std::max(x1, v.x), z0 = std::min(z0, v.z),
      z1 = std::max(z1, v.z);
    }
  }
  Polygon outline;
  outline.vertices = {{x0, 0, z0}, {x0, 0, z1}, {x1, 0, z1}, {x1, 0, z0}};
  const Scene whole = with_polygons(mesh, {outline});
  for (const VisibilityAlgorithmInfo& info : VisibilityRegistry::instance().all()) {
    const Coverage m = coverage(mesh, info.name);
    EXPECT_EQ(m.max_complexity, 1u) << info.name << ": a pixel drawn twice";
    EXPECT_EQ(m.covered, coverage(whole, info.name).covered) << info.name << ": a crack";
  }
}

// Planes through the eye with near = 1e-9: clipped window points that divide by w ~ 0 must not
// reach the fixed-point grid (they overflowed int64 there); such polygons are edge-on, not drawn,
// and every algorithm draws the quad behind them as the reference does.
TEST(HardCases, PlanesThroughTheEyeAtATinyNearDistanceAreEdgeOnNotUndefined) {
  const Scene scene = load_scene(kScenes / "plane_through_eye.json");
  const ScreenScene screen = build_screen_scene(scene);
  EXPECT_EQ(screen.counts.polygons_degenerate, 2u);
  for (const ScreenPolygon& p : screen.polygons) {
    for (const glm::dvec3& w : p.window) {
      EXPECT_TRUE(std::isfinite(w.x) && std::isfinite(w.y) && std::isfinite(w.z))
          << "polygon " << p.id;
      EXPECT_LE(std::abs(w.x), 4.0 * screen.width()) << "polygon " << p.id;
    }
    EXPECT_NE(p.id, 2u) << "the plane x = 0 holds the eye";
    EXPECT_NE(p.id, 3u) << "the tilted plane holds the eye";
  }
  std::string ours;
  for (const VisibilityAlgorithmInfo& info : VisibilityRegistry::instance().all()) {
    if (info.name != "gl") ours += (ours.empty() ? "" : ",") + info.name;
  }
  const VisibilityExperiment e =
      run_visibility_experiment(screen, parse_visibility_choices(ours), {}, 1);
  for (const VisibilityResult& r : e.results) {
    EXPECT_EQ(r.error.pixels_differing, 0u) << r.run.label;
    EXPECT_EQ(r.run.frame.counters.get("visibility/pixels_covered"), 2688.0) << r.run.label;
  }
}

TEST(HardCases, SixtyFourSliversCoverTheirWedgeOnceWithNoCrack) {
  const Scene scene = load_scene(kScenes / "slivers.json");
  constexpr std::size_t kSlivers = 64;
  std::vector<Polygon> fan(scene.polygons.begin(), scene.polygons.begin() + kSlivers);
  Polygon wedge;
  wedge.vertices.push_back(fan[0].vertices[0]);  // the apex
  for (const Polygon& p : fan) wedge.vertices.push_back(p.vertices[1]);
  wedge.vertices.push_back(fan.back().vertices[2]);
  const Scene slivers = with_polygons(scene, fan);
  const Scene whole = with_polygons(scene, {wedge});
  for (const VisibilityAlgorithmInfo& info : VisibilityRegistry::instance().all()) {
    const Coverage s = coverage(slivers, info.name);
    EXPECT_EQ(s.max_complexity, 1u) << info.name;
    EXPECT_EQ(s.covered, coverage(whole, info.name).covered) << info.name;
    EXPECT_GT(s.covered, 5000.0);
  }
}

}  // namespace
}  // namespace cgw
