// The OpenGL peer (llvmpipe through OSMesa) against our reference: where it must agree, and the
// two measured ways it differs (24-bit depth, and its fill convention on edges through sample
// rows).
#include "gl/gl_peer.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>
#include <string>
#include <vector>

#include "measure/visibility_experiment.h"
#include "scene/scene_loader.h"

namespace cgw {
namespace {

const std::filesystem::path kScenes = std::filesystem::path(CGW_SOURCE_DIR) / "scenes";

// Scenes with no edge through a sample row and no near-tie in 24-bit depth: GL must agree.
const std::vector<std::string> kMustMatch{"default.json",
                                          "concave.json",
                                          "near_plane_crossing.json",
                                          "huge_coordinates.json",
                                          "backface_perspective.json",
                                          "diagonal_split.json",
                                          "depth_precision_1e1.json",
                                          "depth_precision_1e2.json",
                                          "depth_precision_1e3.json"};

// Where 24 bits of depth cannot hold the scene's gaps: errors inside polygons are owed there.
// (plane_through_eye.json's near distance of 1e-9 leaves GL none: at z = -3 every window depth
// rounds to the cleared 1.0, so GL draws nothing there.)
bool is_deep_precision_demo(const std::string& name) {
  return name == "depth_precision_1e4.json" || name == "depth_precision_1e5.json" ||
         name == "depth_precision_1e6.json" || name == "plane_through_eye.json";
}

VisibilityExperiment run(const std::filesystem::path& scene, const std::string& algorithms) {
  gl::register_gl_peer();
  return run_visibility_experiment(build_screen_scene(load_scene(scene)),
                                   parse_visibility_choices(algorithms), {}, 1);
}

TEST(GlPeer, IsRegisteredOnceAndIsNotExact) {
  gl::register_gl_peer();
  gl::register_gl_peer();
  const VisibilityAlgorithmInfo& info = VisibilityRegistry::instance().get("gl");
  EXPECT_FALSE(info.exact);
  EXPECT_FALSE(info.is_reference);
}

TEST(GlPeer, MatchesTheReferenceWhereNoEdgeRunsThroughASampleRow) {
  for (const std::string& name : kMustMatch) {
    const VisibilityExperiment e = run(kScenes / name, "gl");
    EXPECT_EQ(e.results[0].error.pixels_differing, 0u) << name;
  }
}

TEST(GlPeer, ItsTwentyFourBitDepthZFightsWhereOurFixed24Does) {
  // GL interpolates its own (single-precision) depth, so the pixels are not the same ones, but
  // it loses the gap at the same distances and by a similar amount.
  for (int exponent = 1; exponent <= 6; ++exponent) {
    const std::string name = "depth_precision_1e" + std::to_string(exponent) + ".json";
    const VisibilityExperiment e = run(kScenes / name, "gl,zbuffer:depth-format=fixed24");
    const double gl = static_cast<double>(e.results[0].error.pixels_differing);
    const double ours = static_cast<double>(e.results[1].error.pixels_differing);
    if (ours == 0.0) {
      EXPECT_EQ(gl, 0.0) << name;
    } else {
      EXPECT_GT(gl, 0.6 * ours) << name;
      EXPECT_LT(gl, 1.4 * ours) << name;
    }
  }
}

TEST(GlPeer, CountsFragmentsThroughItsStencilLikeOurRasteriser) {
  const VisibilityExperiment e = run(kScenes / "default.json", "gl,zbuffer");
  EXPECT_EQ(e.results[0].run.frame.counters.get("visibility/fragments"),
            e.results[1].run.frame.counters.get("visibility/fragments"));
  EXPECT_EQ(e.results[0].run.frame.depth_complexity, e.results[1].run.frame.depth_complexity);
}

TEST(GlPeer, ItsFillConventionShowsWhereEdgesRunThroughPixelCentres) {
  // The fan's shared vertex sits on a pixel centre and its edges cross sample points.
  EXPECT_GT(run(kScenes / "triangle_fan.json", "gl").results[0].error.pixels_differing, 0u);
}

// Two faces in one plane (a wall's two sides): their depths tie exactly for us (lower id wins),
// but GL interpolates each triangle's depth in single precision, so the twins z-fight.
bool coplanar(const ScreenScene& screen, PolygonId a, PolygonId b) {
  const ScreenPolygon* pa = nullptr;
  const ScreenPolygon* pb = nullptr;
  for (const ScreenPolygon& p : screen.polygons) {
    if (p.id == a) pa = &p;
    if (p.id == b) pb = &p;
  }
  if (pa == nullptr || pb == nullptr) return false;
  const double same_way = glm::dot(pa->eye_normal, pb->eye_normal);
  return std::abs(std::abs(same_way) - 1.0) < 1e-12 &&
         std::abs(pa->eye_offset - (same_way > 0 ? pb->eye_offset : -pb->eye_offset)) < 1e-9;
}

TEST(GlPeer, DiffersOnlyOnPolygonBoundariesOrBetweenCoplanarTwinsOnEveryShippedScene) {
  gl::register_gl_peer();
  std::size_t coplanar_pixels = 0;
  for (const auto& entry : std::filesystem::directory_iterator(kScenes)) {
    const std::string name = entry.path().filename().string();
    if (entry.path().extension() != ".json" || is_deep_precision_demo(name)) continue;
    const Scene scene = load_scene(entry.path());
    const ScreenScene screen = build_screen_scene(scene);
    const VisibilityExperiment e =
        run_visibility_experiment(screen, parse_visibility_choices("gl"), {}, 1);
    const std::vector<PolygonId>& gl_ids = e.results[0].run.frame.ids;
    const IdDifference& d = e.results[0].error;
    // Every differing pixel lies on a boundary of the reference image: a 4-neighbour shows
    // another id. Nothing differs inside a polygon.
    const VisibilityFrame& ref = e.reference;
    for (int j = 0; j < ref.height; ++j) {
      for (int i = 0; i < ref.width; ++i) {
        if (d.mask[ref.index(i, j)] == 0) continue;
        const PolygonId id = ref.ids[ref.index(i, j)];
        bool on_boundary = false;
        for (const auto& [di, dj] : {std::pair{1, 0}, {-1, 0}, {0, 1}, {0, -1}}) {
          const int x = i + di, y = j + dj;
          if (x >= 0 && y >= 0 && x < ref.width && y < ref.height) {
            on_boundary |= ref.ids[ref.index(x, y)] != id;
          }
        }
        if (!on_boundary && coplanar(screen, id, gl_ids[ref.index(i, j)])) {
          ++coplanar_pixels;
          continue;
        }
        EXPECT_TRUE(on_boundary) << name << " pixel " << i << "," << j;
      }
    }
  }
  // The shipped scenes avoid coplanar faces; the count is kept for when one adds them.
  RecordProperty("coplanar_pixels", static_cast<int>(coplanar_pixels));
}

}  // namespace
}  // namespace cgw
