// Each shading problem the notes list, as a shipped scene and the number it shows; and the
// shading family's invariants: every visibility algorithm shades the same, the reference is the
// exact surface, tessellation and interpolation errors shrink as they should.
#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>

#include "frame/render_frame.h"
#include "scene/scene_loader.h"

namespace cgw {
namespace {

const std::filesystem::path kScenes = std::filesystem::path(CGW_SOURCE_DIR) / "scenes";

struct Rendered {
  Scene scene;
  ScreenScene screen;
  Frame frame;
};

Frame render(const Scene& scene, const ScreenScene& screen, const std::string& shading,
             const std::string& illumination = "blinn",
             const std::string& interpolation = "perspective",
             const std::string& visibility = "zbuffer") {
  Recipe r;
  r.set(Stage::shading, shading);
  r.set(Stage::illumination, illumination);
  r.set(Stage::interpolation, interpolation);
  r.set(Stage::visibility, visibility);
  return render_frame(scene, screen, r);
}

double brightness(const Frame& f, int i, int j) {
  return f.color()[std::size_t(j) * std::size_t(f.width()) + std::size_t(i)].x;
}

double peak(const Frame& f) {
  double p = 0;
  for (const glm::vec3& c : f.color()) p = std::max(p, double(c.x));
  return p;
}

FrameComparison against_exact(const Scene& scene, const ScreenScene& screen, const Frame& f) {
  return compare_frames(f, render_frame(scene, screen, reference_recipe(f.recipe)));
}

TEST(ShadingScenes, GouraudMissesTheHighlightInsideATrianglePhongFindsIt) {
  const Scene scene = load_scene(kScenes / "shading_missed_highlight.json");
  const ScreenScene screen = build_screen_scene(scene);
  const Frame phong = render(scene, screen, "phong"), gouraud = render(scene, screen, "gouraud");
  // At the centre L = V = N: diffuse 0.3 plus the full specular 0.7. The corners see no highlight
  // ((N.H)^200 ~ 1e-16 there), so Gouraud's brightest is a corner's diffuse term, 0.3 cos 43 deg.
  EXPECT_NEAR(peak(phong), 1.0, 0.01);
  EXPECT_LT(peak(gouraud), 0.23);
  EXPECT_NEAR(brightness(phong, 100, 100), 1.0, 0.01);
  EXPECT_LT(brightness(gouraud, 100, 100), 0.23);
}

TEST(ShadingScenes, FlatShadingStepsAtEveryEdgeGouraudIsContinuousButKinked) {
  const Scene scene = load_scene(kScenes / "shading_mach_bands.json");
  const ScreenScene screen = build_screen_scene(scene);
  const Frame flat = render(scene, screen, "flat", "lambert"),
              gouraud = render(scene, screen, "gouraud", "lambert");
  const int row = 100;
  double flat_jump = 0, gouraud_jump = 0, gouraud_kink = 0;
  for (int i = 1; i + 1 < flat.width(); ++i) {
    if (flat.visibility.frame.ids[std::size_t(row * flat.width() + i - 1)] == kBackgroundId)
      continue;
    if (flat.visibility.frame.ids[std::size_t(row * flat.width() + i + 1)] == kBackgroundId)
      continue;
    flat_jump =
        std::max(flat_jump, std::abs(brightness(flat, i + 1, row) - brightness(flat, i, row)));
    gouraud_jump = std::max(
        gouraud_jump, std::abs(brightness(gouraud, i + 1, row) - brightness(gouraud, i, row)));
    const double second = brightness(gouraud, i + 1, row) - 2 * brightness(gouraud, i, row) +
                          brightness(gouraud, i - 1, row);
    gouraud_kink = std::max(gouraud_kink, std::abs(second));
  }
  EXPECT_GT(flat_jump, 0.05);      // a visible step between facets
  EXPECT_LT(gouraud_jump, 0.012);  // no step: neighbouring pixels within about three 8-bit steps
  EXPECT_GT(gouraud_kink, 0.002);  // but the slope changes at the edges
}

TEST(ShadingScenes, GouraudOfAQuadDependsOnItsDiagonal) {
  const Scene a = load_scene(kScenes / "shading_saddle_quad.json");
  const Scene b = load_scene(kScenes / "shading_saddle_quad_rotated.json");
  const ScreenScene sa = build_screen_scene(a), sb = build_screen_scene(b);
  const Frame fa = render(a, sa, "gouraud", "lambert"), fb = render(b, sb, "gouraud", "lambert");
  // Bilinear interpolation of the corners (1, 0, 1, 0) would give 0.5 at the centre; a triangle
  // split gives the diagonal's two corners.
  const double ca = brightness(fa, 100, 100), cb = brightness(fb, 100, 100);
  EXPECT_GT(std::abs(ca - cb), 0.9) << ca << " " << cb;
  EXPECT_NEAR(std::min(ca, cb), 0.0, 0.05);
  EXPECT_NEAR(std::max(ca, cb), 1.0, 0.05);
  EXPECT_NE(fa.image().pixels, fb.image().pixels);  // the same quad, listed from another corner
}

TEST(ShadingScenes, AT_JunctionLeavesASeamUnderGouraudShading) {
  const Scene scene = load_scene(kScenes / "shading_t_junction.json");
  const ScreenScene screen = build_screen_scene(scene);
  const Frame g = render(scene, screen, "gouraud", "lambert");
  const Frame flat = render(scene, screen, "flat", "lambert");
  // Find the shared edge on the middle row: the first column of the small quads.
  const int row = g.height() / 2;
  int edge = -1;
  for (int i = 1; i < g.width(); ++i) {
    const std::size_t k = std::size_t(row * g.width() + i);
    if (g.visibility.frame.ids[k] != g.visibility.frame.ids[k - 1] &&
        g.visibility.frame.ids[k - 1] == 1)
      edge = i;
  }
  ASSERT_GT(edge, 0);
  const double seam = std::abs(brightness(g, edge, row) - brightness(g, edge - 1, row));
  EXPECT_GT(seam, 0.2) << "the T-vertex's colour (its own normal) against the large quad's edge";
  EXPECT_LT(std::abs(brightness(flat, edge, row) - brightness(flat, edge - 1, row)),
            1e-6);  // same plane, same light
}

TEST(ShadingScenes, UnrepresentativeVertexNormalsMakeACorrugatedStripLookFlat) {
  const Scene scene = load_scene(kScenes / "shading_corrugated.json");
  const ScreenScene screen = build_screen_scene(scene);
  // Over the inner facets: the two end facets' outer vertices have one face each.
  const PolygonId first = 1, last = PolygonId(scene.polygons.size());
  const auto spread = [&](const Frame& f) {
    double lo = 1e9, hi = -1e9;
    for (std::size_t k = 0; k < f.color().size(); ++k) {
      const PolygonId id = f.visibility.frame.ids[k];
      if (id == kBackgroundId || id == first || id == last) continue;
      lo = std::min(lo, double(f.color()[k].x));
      hi = std::max(hi, double(f.color()[k].x));
    }
    return hi - lo;
  };
  EXPECT_LT(spread(render(scene, screen, "gouraud", "lambert")),
            1e-6);  // every inner vertex normal is (0, 0, 1)
  EXPECT_LT(spread(render(scene, screen, "phong", "lambert")), 1e-6);
  EXPECT_GT(spread(render(scene, screen, "flat", "lambert")), 0.3);  // the faces' own normals
}

TEST(ShadingScenes, ScreenSpaceInterpolationDistortsPerspectiveCorrectDoesNot) {
  const Scene scene = load_scene(kScenes / "shading_perspective.json");
  const ScreenScene screen = build_screen_scene(scene);
  const FrameComparison correct =
      against_exact(scene, screen, render(scene, screen, "phong", "lambert", "perspective"));
  const FrameComparison affine =
      against_exact(scene, screen, render(scene, screen, "phong", "lambert", "screen"));
  EXPECT_GE(correct.error.within_one_step, 0.999);
  EXPECT_GT(affine.error.rmse, 20 * std::max(correct.error.rmse, 1e-4));
  EXPECT_LT(affine.error.within_one_step, 0.5);
}

TEST(ShadingScenes, EveryExactVisibilityAlgorithmShadesTheSameImage) {
  const Scene scene = load_scene(kScenes / "shading_spheres.json");
  const ScreenScene screen = build_screen_scene(scene);
  const Frame reference = render(scene, screen, "phong", "blinn", "perspective", "raycast");
  for (const VisibilityAlgorithmInfo& info : VisibilityRegistry::instance().all()) {
    if (!info.exact || info.independent_peer) continue;
    const Frame f = render(scene, screen, "phong", "blinn", "perspective", info.name);
    EXPECT_EQ(f.color(), reference.color()) << info.name;
  }
}

TEST(ShadingScenes, TheReferenceHitsTheTrueSurfaceAndBetterShadingIsCloserToIt) {
  const Scene scene = load_scene(kScenes / "shading_spheres.json");
  const ScreenScene screen = build_screen_scene(scene);
  const Frame exact = render(scene, screen, "exact");
  const double hits = exact.counters.get("shading/exact_hits"),
               misses = exact.counters.get("shading/exact_fallbacks");
  EXPECT_GT(hits, 20 * misses);  // misses only along silhouettes
  const double flat = against_exact(scene, screen, render(scene, screen, "flat")).error.rmse;
  const double gouraud = against_exact(scene, screen, render(scene, screen, "gouraud")).error.rmse;
  const double phong = against_exact(scene, screen, render(scene, screen, "phong")).error.rmse;
  EXPECT_GT(flat, gouraud);
  EXPECT_GT(gouraud, phong);
  EXPECT_GT(
      phong,
      0.0);  // the tessellation still shows at the silhouettes and in the normals' interpolation
}

Scene sphere_scene(int slices) {
  const std::string text =
      R"({"image": {"width": 160, "height": 120}, "camera": {"eye": [0, 0, 4], "fovy": 40},
    "materials": [{"name": "m", "diffuse": [0.7, 0.7, 0.7], "specular": [0.5, 0.5, 0.5], "exponent": 30}],
    "lights": [{"type": "point", "position": [3, 3, 4]}],
    "surfaces": [{"type": "sphere", "radius": 1, "slices": )" +
      std::to_string(slices) + R"(, "stacks": )" + std::to_string(slices / 2) +
      R"(, "material": "m"}]})";
  return parse_scene(text, "sphere", std::filesystem::temp_directory_path());
}

TEST(ShadingScenes, GouraudAndPhongConvergeToTheExactSurfaceAsTheTessellationIsRefined) {
  double previous_gouraud = 1e9, previous_phong = 1e9;
  for (int slices : {8, 16, 32, 64}) {
    const Scene scene = sphere_scene(slices);
    const ScreenScene screen = build_screen_scene(scene);
    const double g = against_exact(scene, screen, render(scene, screen, "gouraud")).error.rmse;
    const double p = against_exact(scene, screen, render(scene, screen, "phong")).error.rmse;
    EXPECT_LT(g, previous_gouraud) << slices;
    EXPECT_LT(p, previous_phong) << slices;
    EXPECT_LT(p, g) << slices;
    previous_gouraud = g, previous_phong = p;
  }
}

TEST(ShadingScenes, FlatLightsOncePerPolygonGouraudOncePerVertexPhongOncePerPixel) {
  const Scene scene = load_scene(kScenes / "shading_spheres.json");
  const ScreenScene screen = build_screen_scene(scene);
  const Frame flat = render(scene, screen, "flat"), gouraud = render(scene, screen, "gouraud"),
              phong = render(scene, screen, "phong");
  const double seen = flat.counters.get("visibility/pixels_covered");
  EXPECT_EQ(flat.counters.get("shading/lighting_evaluations"),
            flat.counters.get("shading/polygons_lit"));
  EXPECT_EQ(gouraud.counters.get("shading/lighting_evaluations"),
            gouraud.counters.get("shading/vertices_lit"));
  EXPECT_EQ(gouraud.counters.get("shading/vertices_lit"),
            3 * flat.counters.get("shading/polygons_lit") + 1);  // the floor quad: 4
  EXPECT_EQ(phong.counters.get("shading/lighting_evaluations"), seen);
  EXPECT_LE(phong.counters.get("shading/pow_calls"), 3 * seen);  // at most one per light
}

}  // namespace
}  // namespace cgw
