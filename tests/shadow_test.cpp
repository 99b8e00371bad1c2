// The shadow family: each hard case as a shipped scene and the number it shows against the
// reference (shadow-rays), and the family's invariants: shadow-polygons agrees with shadow-rays
// but on shadow edges, a slope-scaled bias cures the shadow z-buffer's acne, a constant one makes
// light leak, coarse maps alias, every ray caster casts the same shadows.
#include <gtest/gtest.h>

#include <filesystem>

#include "frame/render_frame.h"
#include "scene/scene_loader.h"
#include "shadow/detail_pieces.h"
#include "shadow/light_views.h"
#include "visibility/visibility_algorithm.h"

namespace cgw {
namespace {

const std::filesystem::path kScenes = std::filesystem::path(CGW_SOURCE_DIR) / "scenes";

struct Shadowed {
  Frame frame;
  ShadowComparison against_rays;
};

Shadowed shadowed(const Scene& scene, const ScreenScene& screen, const std::string& shadow,
                  const std::string& shading = "phong") {
  Recipe r;
  r.set(Stage::shading, shading);
  r.set(Stage::shadow, shadow);
  Frame f = render_frame(scene, screen, r);
  const Frame reference = render_frame(scene, screen, reference_recipe(r, Stage::shadow));
  FrameComparison c = compare_frames(f, reference);
  EXPECT_TRUE(c.shadow.has_value());
  return {std::move(f), c.shadow.value_or(ShadowComparison{})};
}

struct Loaded {
  Scene scene;
  ScreenScene screen;
  explicit Loaded(const std::string& name)
      : scene(load_scene(kScenes / (name + ".json"))), screen(build_screen_scene(scene)) {}
};

TEST(ShadowScenes, ZeroBiasAcneOnTheCornellBoxIsCuredByASlopeScaledBias) {
  for (const char* name : {"shadow_cornell_box_30", "shadow_cornell_box_85"}) {
    SCOPED_TRACE(name);
    const Loaded s(name);
    const Shadowed zero = shadowed(s.scene, s.screen, "shadow-zbuffer");
    EXPECT_GT(zero.against_rays.acne_pixels, 5000u) << "lit surfaces shadow themselves";
    const Shadowed slope = shadowed(s.scene, s.screen, "shadow-zbuffer:slope-bias=1");
    EXPECT_EQ(slope.against_rays.acne_pixels, 0u);
    // What is left is at shadow edges: a few texels' worth, not the surfaces.
    EXPECT_LT(slope.against_rays.aliasing_pixels + slope.against_rays.leak_pixels, 300u);
  }
}

TEST(ShadowScenes, AConstantBiasThickerThanTheWallLetsLightLeakUnderIt) {
  const Loaded s("shadow_thin_wall");
  const Shadowed slope = shadowed(s.scene, s.screen, "shadow-zbuffer:slope-bias=1");
  std::uint64_t last = 0;
  for (const char* bias : {"0.02", "0.1", "0.3"}) {
    const Shadowed b =
        shadowed(s.scene, s.screen, std::string("shadow-zbuffer:slope-bias=1:bias=") + bias);
    EXPECT_GE(b.against_rays.leak_pixels, last) << "bias " << bias;
    last = b.against_rays.leak_pixels;
  }
  EXPECT_GT(last, 5 * slope.against_rays.leak_pixels + 50) << "0.3 is more than the wall's 0.04";
}

TEST(ShadowScenes, AThinPolesShadowAliasesInACoarseMap) {
  const Loaded s("shadow_pole");
  const Shadowed coarse = shadowed(s.scene, s.screen, "shadow-zbuffer:slope-bias=1:resolution=64");
  const Shadowed fine = shadowed(s.scene, s.screen, "shadow-zbuffer:slope-bias=1:resolution=1024");
  EXPECT_GT(coarse.against_rays.leak_pixels + coarse.against_rays.aliasing_pixels, 60u);
  EXPECT_LT(fine.against_rays.leak_pixels + fine.against_rays.aliasing_pixels,
            (coarse.against_rays.leak_pixels + coarse.against_rays.aliasing_pixels) / 4);
}

// Every pixel where `kind` is set has a 4-neighbour whose reference factor differs: it lies on a
// shadow's edge.
bool differences_only_on_shadow_edges(const Frame& reference, const ShadowComparison& c) {
  const ShadowFactors& r = reference.shadow;
  const int w = reference.width(), h = reference.height();
  for (int j = 0; j < h; ++j) {
    for (int i = 0; i < w; ++i) {
      const std::size_t k = std::size_t(j) * std::size_t(w) + std::size_t(i);
      if (!c.kind[k]) continue;
      bool edge = false;
      for (auto [di, dj] : {std::pair{1, 0}, {-1, 0}, {0, 1}, {0, -1}}) {
        const int ni = i + di, nj = j + dj;
        if (ni < 0 || nj < 0 || ni >= w || nj >= h) continue;
        const std::size_t n = std::size_t(nj) * std::size_t(w) + std::size_t(ni);
        for (std::size_t l = 0; l < r.lights; ++l) edge = edge || r.at(n, l) != r.at(k, l);
      }
      if (!edge) return false;
    }
  }
  return true;
}

TEST(ShadowScenes, ShadowPolygonsAgreeWithShadowRaysButOnShadowEdges) {
  for (const char* name : {"shadow_cornell_box_30", "shadow_cornell_box_85", "shadow_grazing_light",
                           "shadow_thin_wall", "shadow_pole"}) {
    SCOPED_TRACE(name);
    const Loaded s(name);
    Recipe r;
    r.set(Stage::shading, "phong");
    r.set(Stage::shadow, "shadow-polygons");
    const Frame detail = render_frame(s.scene, s.screen, r);
    const Frame rays = render_frame(s.scene, s.screen, reference_recipe(r));
    const ShadowComparison c = *compare_frames(detail, rays).shadow;
    EXPECT_GT(c.compared, 10000u);
    EXPECT_LE(c.acne + c.aliasing + c.leaks, c.compared / 1000);
    EXPECT_TRUE(differences_only_on_shadow_edges(rays, c));
    EXPECT_GT(detail.counters.get("shadow/detail_polygons"), 0.0);
    EXPECT_GT(detail.counters.get("shadow/lit_pieces"), 0.0);
    EXPECT_GT(detail.counters.get("shadow/shadowed_pieces"), 0.0);
  }
}

// The notes' detail polygons: a receiver cut into convex pieces that tile it, lit or in one
// shadow, the shadowed ones covering exactly the union of the shadows on it.
TEST(ShadowDetailPieces, PiecesTileTheReceiverAndTheShadowedOnesCoverTheShadows) {
  const std::vector<glm::dvec2> square = {{0, 0}, {4, 0}, {4, 4}, {0, 4}};
  // A triangle inside (area 2), a square over the right edge (inside: 1 x 2), and a clockwise
  // square overlapping the first shadow (adds 1 x 1 outside it).
  const std::vector<std::pair<PolygonId, std::vector<glm::dvec2>>> shadows = {
      {7, {{1, 1}, {3, 1}, {1, 3}}},
      {8, {{3, 2}, {5, 2}, {5, 4}, {3, 4}}},
      {9, {{0, 0}, {0, 1}, {1, 1}, {1, 0}}}};
  const std::vector<DetailPiece> pieces = split_into_detail_pieces(square, shadows, 1000);
  double lit = 0, shadowed = 0;
  for (const DetailPiece& p : pieces) {
    const double a = area_of(p.outline);
    EXPECT_GT(a, 0.0) << "each piece counter-clockwise, not degenerate";
    for (std::size_t i = 0; i < p.outline.size(); ++i) {  // convex: every turn to the left
      const glm::dvec2 u = p.outline[(i + 1) % p.outline.size()] - p.outline[i];
      const glm::dvec2 v =
          p.outline[(i + 2) % p.outline.size()] - p.outline[(i + 1) % p.outline.size()];
      EXPECT_GE(u.x * v.y - u.y * v.x, -1e-12);
    }
    (p.shadowed_by == kBackgroundId ? lit : shadowed) += a;
  }
  EXPECT_NEAR(lit + shadowed, 16.0, 1e-12);
  EXPECT_NEAR(shadowed, 2.0 + 2.0 + 1.0, 1e-12);
  const auto state_at = [&](glm::dvec2 q) {
    for (const DetailPiece& p : pieces) {
      if (p.contains(q)) return p.shadowed_by;
    }
    return PolygonId(999);
  };
  EXPECT_EQ(state_at({1.5, 1.5}), 7u);
  EXPECT_EQ(state_at({3.5, 3.0}), 8u);
  EXPECT_EQ(state_at({0.5, 0.5}), 9u);
  EXPECT_EQ(state_at({3.0, 0.5}), kBackgroundId);
  EXPECT_THROW(split_into_detail_pieces(square, shadows, 2), AlgorithmError);
}

TEST(ShadowScenes, NoShadowsAreMeasuredAgainstTheTrueOnes) {
  const Loaded s("shadow_thin_wall");
  const Shadowed none = shadowed(s.scene, s.screen, "none");
  EXPECT_GT(none.against_rays.leak_pixels, 5000u) << "the whole shadow behind the wall is lit";
  EXPECT_EQ(none.against_rays.acne_pixels + none.against_rays.aliasing_pixels, 0u);
}

TEST(ShadowFamily, BothCastersCastTheSameShadows) {
  const Loaded s("shadow_cornell_box_30");
  Recipe r;
  r.set(Stage::shading, "phong");
  r.set(Stage::shadow, "shadow-rays:caster=brute-force");
  const Frame brute = render_frame(s.scene, s.screen, r);
  for (const char* caster :
       {"shadow-rays", "shadow-rays:caster=kdtree"}) {  // the default: bvh-fast
    r.set(Stage::shadow, caster);
    const Frame tree = render_frame(s.scene, s.screen, r);
    EXPECT_EQ(brute.shadow.factor, tree.shadow.factor) << caster;
    EXPECT_EQ(brute.color(), tree.color()) << caster;
    if (std::string(caster) ==
        "shadow-rays:caster=kdtree") {  // the fast one tests triangles four at a time
      EXPECT_LT(tree.counters.get("shadow/triangle_tests"),
                brute.counters.get("shadow/triangle_tests") / 2);
    }
  }
}

TEST(ShadowFamily, APointLightHasACubeOfSixMapsADirectionalOne) {
  const Loaded pole("shadow_pole"), box("shadow_cornell_box_30");
  const Shadowed p = shadowed(pole.scene, pole.screen, "shadow-zbuffer:resolution=64");
  const Shadowed b = shadowed(box.scene, box.screen, "shadow-zbuffer:resolution=64");
  EXPECT_EQ(p.frame.counters.get("shadow/maps"), 6.0);
  EXPECT_EQ(b.frame.counters.get("shadow/maps"), 1.0);
  ASSERT_EQ(p.frame.shadows->depth_maps(0).size(), 6u);
  EXPECT_GT(p.frame.counters.get("shadow/texels_written"), 64.0 * 64.0);
  // Each direction belongs to one face: the one the offset is largest along.
  Light light;
  light.position = {1, 2, 3};
  EXPECT_EQ(light_view_of(light, {5, 2, 3}), 0u);
  EXPECT_EQ(light_view_of(light, {1, -5, 3}), 3u);
  EXPECT_EQ(light_view_of(light, {1, 2, -9}), 5u);
}

TEST(ShadowFamily, AnyVisibilityAlgorithmDrawsTheSameDepthMap) {
  // The exact visibility algorithms give the same ids from the light, so the same shadows.
  const Loaded s("shadow_thin_wall");
  const Shadowed z = shadowed(s.scene, s.screen, "shadow-zbuffer:resolution=128:slope-bias=1");
  for (const char* visibility :
       {"painter", "scanline", "warnock", "raycast-kdtree", "scanline-zbuffer"}) {
    const Shadowed other = shadowed(
        s.scene, s.screen,
        std::string("shadow-zbuffer:resolution=128:slope-bias=1:visibility=") + visibility);
    EXPECT_EQ(other.frame.shadow.factor, z.frame.shadow.factor) << visibility;
  }
}

TEST(ShadowFamily, PercentageCloserFilteringSoftensTheEdge) {
  const Loaded s("shadow_pole");
  const Shadowed hard = shadowed(s.scene, s.screen, "shadow-zbuffer:slope-bias=3");
  const Shadowed soft = shadowed(s.scene, s.screen, "shadow-zbuffer:slope-bias=3:pcf=5");
  auto fractional = [](const Frame& f) {
    std::size_t n = 0;
    for (float v : f.shadow.factor) n += v > 0.0f && v < 1.0f ? 1 : 0;
    return n;
  };
  EXPECT_EQ(fractional(hard.frame), 0u);
  EXPECT_GT(fractional(soft.frame), 100u);
  EXPECT_EQ(soft.frame.counters.get("shadow/depth_compares"),
            25.0 * soft.frame.counters.get("shadow/queries"));
}

TEST(ShadowFamily, EveryShadingMethodAsksAtItsOwnPoints) {
  const Loaded s("shadow_thin_wall");
  for (const char* shading : {"flat", "gouraud", "phong", "exact"}) {
    SCOPED_TRACE(shading);
    const Shadowed with = shadowed(s.scene, s.screen, "shadow-rays", shading);
    Recipe r;
    r.set(Stage::shading, shading);
    const Frame without = render_frame(s.scene, s.screen, r);
    // The light side of the wall is lit either way; the floor behind it only without shadows.
    double darker = 0;
    for (std::size_t k = 0; k < without.color().size(); ++k)
      darker += without.color()[k].x - with.frame.color()[k].x;
    if (std::string(shading) == "flat") {
      // One evaluation at the floor's centroid, which the wall does not hide from the light.
      EXPECT_EQ(with.frame.counters.get("shadow/queries"),
                with.frame.counters.get("shading/light_terms") +
                    with.frame.counters.get("shadow/occluded"));
    } else {
      EXPECT_GT(darker, 100.0);
    }
  }
}

TEST(ShadowFamily, BadChoicesAreClearErrors) {
  Recipe r;
  EXPECT_THROW(r.set(Stage::shadow, "shadow-map"), UsageError);
  EXPECT_THROW(r.set(Stage::shadow, "shadow-zbuffer:resolution=8"), UsageError);
  EXPECT_THROW(r.set(Stage::shadow, "shadow-zbuffer:pcf=4"), UsageError);
  EXPECT_THROW(r.set(Stage::shadow, "shadow-zbuffer:visibility=nothing"), UsageError);
  EXPECT_THROW(r.set(Stage::shadow, "shadow-zbuffer:bias=-1"), UsageError);
  const Loaded s("shadow_cornell_box_30");
  r.set(Stage::shading, "phong");
  r.set(Stage::shadow, "shadow-polygons:max-polygons=5");
  EXPECT_THROW(render_frame(s.scene, s.screen, r), AlgorithmError);
  r.set(Stage::shadow, "shadow-rays");
  r.set(Stage::shading, "phong:precision=float");
  EXPECT_THROW(render_frame(s.scene, s.screen, r), UsageError);
}

TEST(ShadowFamily, TheReferenceCastsShadowRaysWhenShadowsAreAskedFor) {
  Recipe r;
  r.set(Stage::shading, "gouraud");
  EXPECT_EQ(reference_recipe(r).get(Stage::shadow), "none");
  EXPECT_EQ(reference_recipe(r, Stage::shadow).get(Stage::shadow), "shadow-rays");
  r.set(Stage::shadow, "shadow-zbuffer:bias=0.1");
  EXPECT_EQ(reference_recipe(r).get(Stage::shadow), "shadow-rays");
  EXPECT_NE(r.label().find("shadow-zbuffer:bias=0.1"), std::string::npos);
}

}  // namespace
}  // namespace cgw
