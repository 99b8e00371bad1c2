// The transparency family: both models' formulas, every order against the A-buffer (the
// reference), and the hard cases as shipped scenes: interpenetrating and cyclic panes that no
// order of whole polygons blends right, more layers than depth peeling's passes.
#include <gtest/gtest.h>

#include <filesystem>

#include "frame/render_frame.h"
#include "scene/scene_loader.h"
#include "transparency/composite.h"
#include "visibility/visibility_algorithm.h"

namespace cgw {
namespace {

const std::filesystem::path kScenes = std::filesystem::path(CGW_SOURCE_DIR) / "scenes";

struct Loaded {
  Scene scene;
  ScreenScene screen;
  explicit Loaded(const std::string& name)
      : scene(load_scene(kScenes / (name + ".json"))), screen(build_screen_scene(scene)) {}
};

Frame transparent(const Loaded& s, const std::string& transparency,
                  const std::string& shading = "phong") {
  Recipe r;
  r.set(Stage::shading, shading);
  r.set(Stage::transparency, transparency);
  return render_frame(s.scene, s.screen, r);
}

std::size_t pixels_beyond_one_step(const Frame& f, const Frame& reference) {
  return compare_frames(f, reference).pixels_beyond_one_step;
}

TEST(TransparencyModels, TheNotesFormulas) {
  const glm::dvec3 own(0.8, 0.2, 0.1), behind(0.1, 0.5, 0.9), kt(0.6), filter(0.9, 0.15, 0.1);
  const TransparencySettings interpolated =
      TransparencyRegistry::instance()
          .get("interpolated")
          .create(resolve_options("interpolated", layer_options(), {}));
  const TransparencySettings filtered =
      TransparencyRegistry::instance()
          .get("filtered")
          .create(resolve_options("filtered", layer_options(), {}));
  const glm::dvec3 i = interpolated.blend->over(own, kt, filter, behind);
  const glm::dvec3 f = filtered.blend->over(own, kt, filter, behind);
  for (int c = 0; c < 3; ++c) {
    EXPECT_DOUBLE_EQ(i[c], (1.0 - 0.6) * own[c] + 0.6 * behind[c]);
    EXPECT_DOUBLE_EQ(f[c], own[c] + 0.6 * filter[c] * behind[c]);
  }
  EXPECT_EQ(TransparencyRegistry::instance()
                .get("opaque")
                .create(resolve_options("opaque", {alpha_test_option()}, {}))
                .blend,
            nullptr);
}

TEST(TransparencyModels, OpaqueIsTheFrameWithoutTheStage) {
  const Loaded s("transparency_glass_panes");
  Recipe r;
  r.set(Stage::shading, "phong");
  const Frame before = render_frame(s.scene, s.screen, r);
  const Frame opaque = transparent(s, "opaque");
  EXPECT_EQ(before.color(), opaque.color());
  EXPECT_TRUE(opaque.layers_per_pixel.empty());
  const Frame glass = transparent(s, "interpolated");
  EXPECT_GT(pixels_beyond_one_step(glass, opaque), 10000u) << "the wall shows through";
}

TEST(TransparencyOrders, EveryExactOrderIsTheABuffersToTheBit) {
  for (const char* name :
       {"transparency_glass_panes", "transparency_interpenetration", "transparency_many_layers"}) {
    SCOPED_TRACE(name);
    const Loaded s(name);
    for (const char* model : {"interpolated", "filtered"}) {
      const Frame reference = transparent(s, std::string(model) + ":order=a-buffer");
      EXPECT_GT(reference.counters.get("transparency/fragments_sorted"), 0.0);
      for (const char* order : {"painter", "depth-peeling"}) {
        const Frame f = transparent(s, std::string(model) + ":order=" + order);
        EXPECT_EQ(f.color(), reference.color()) << model << " " << order;
        EXPECT_EQ(f.layers_per_pixel, reference.layers_per_pixel);
      }
    }
  }
}

TEST(TransparencyOrders, TheFirstLayerIsWhatVisibilitySees) {
  const Loaded s("transparency_interpenetration");
  const VisibilityFrame raycast =
      run_visibility(VisibilityRegistry::instance().get("raycast"), {}, s.screen).frame;
  for (LayerOrder order : {LayerOrder::a_buffer, LayerOrder::depth_peeling, LayerOrder::painter}) {
    const Layers layers = collect_layers(s.screen, order, 16, [](PolygonId) { return false; });
    ASSERT_FALSE(layers.frames.empty());
    EXPECT_EQ(layers.frames[0].ids, raycast.ids) << to_string(order);
  }
}

TEST(TransparencyScenes, WholePolygonsSortedByDepthBlendInterpenetrationWrong) {
  const Loaded crossing("transparency_interpenetration");
  const Frame reference = transparent(crossing, "filtered");
  const Frame sorted = transparent(crossing, "filtered:order=depth-sorted");
  EXPECT_GT(pixels_beyond_one_step(sorted, reference), 1000u);
  // Parallel panes at distinct depths: sorting whole polygons is right there.
  const Loaded panes("transparency_glass_panes");
  EXPECT_EQ(transparent(panes, "filtered:order=depth-sorted").color(),
            transparent(panes, "filtered").color());
}

TEST(TransparencyScenes, DepthPeelingLosesTheLayersBehindItsLastPass) {
  const Loaded s("transparency_many_layers");
  const Frame reference = transparent(s, "interpolated");
  EXPECT_EQ(reference.counters.get("transparency/max_layers"), 11.0) << "ten panes and the wall";
  const Frame four = transparent(s, "interpolated:order=depth-peeling:max-layers=4");
  EXPECT_EQ(four.counters.get("transparency/peeling_passes"), 4.0);
  EXPECT_GT(four.counters.get("transparency/pixels_truncated"), 10000.0);
  EXPECT_GT(pixels_beyond_one_step(four, reference), 10000u);
  const Frame all = transparent(s, "interpolated:order=depth-peeling");
  EXPECT_EQ(all.counters.get("transparency/peeling_passes"), 11.0);
  EXPECT_EQ(all.counters.get("transparency/pixels_truncated"), 0.0);
}

TEST(TransparencyScenes, ALayerIsShadedLikeTheVisibleSurface) {
  // One pane over the wall, by hand: the composite is (1 - Kt) I_pane + Kt I_wall, where each I
  // is what the shading method gives that surface seen alone.
  const Loaded s("transparency_glass_panes");
  const Frame glass = transparent(s, "interpolated", "flat");
  Scene without_panes = s.scene;
  for (Polygon& p : without_panes.polygons) {
    if (p.name.find("pane") != std::string::npos)
      p.vertices = {{0, 0, 50}, {0.001, 0, 50}, {0, 0.001, 50}};  // behind the eye
  }
  const ScreenScene wall_screen = build_screen_scene(without_panes);
  Recipe r;
  r.set(Stage::shading, "flat");
  const Frame wall = render_frame(without_panes, wall_screen, r);
  const Frame opaque = render_frame(s.scene, s.screen, r);
  int checked = 0;
  for (std::size_t k = 0; k < glass.color().size(); ++k) {
    if (glass.layers_per_pixel[k] != 2) continue;
    const PolygonId pane = opaque.visibility.frame.ids[k];
    const double kt = transmission_of(s.scene, pane).x;
    for (int c = 0; c < 3; ++c) {
      EXPECT_NEAR(glass.color()[k][c], (1 - kt) * opaque.color()[k][c] + kt * wall.color()[k][c],
                  1e-5);
    }
    ++checked;
  }
  EXPECT_GT(checked, 1000);
}

TEST(TransparencyScenes, AlphaTestingCutsHolesBeforeTheDepthTest) {
  const Loaded s("transparency_cutout");
  const Frame solid = transparent(s, "opaque");
  EXPECT_TRUE(solid.layers_per_pixel.empty()) << "no test: the screen is a solid panel";
  EXPECT_EQ(transparent(s, "opaque:alpha-test=0").color(), solid.color());
  const Frame cut = transparent(s, "opaque:alpha-test=0.5");
  EXPECT_GT(cut.counters.get("transparency/fragments_cut"), 10000.0);
  EXPECT_EQ(cut.counters.get("transparency/max_layers"), 1.0) << "opaque: the first fragment kept";
  // Through the holes the wall shows: about half the screen's pixels change.
  EXPECT_GT(pixels_beyond_one_step(cut, solid), 10000u);
  // With glass behind the screen, every exact order cuts the same holes.
  const Frame reference = transparent(s, "interpolated:alpha-test=0.5");
  for (const char* order : {"painter", "depth-peeling", "depth-sorted"}) {
    EXPECT_EQ(transparent(s, std::string("interpolated:alpha-test=0.5:order=") + order).color(),
              reference.color())
        << order;
  }
  EXPECT_NE(reference.color(), cut.color()) << "the pane is seen through the holes";
}

// scenes/alpha_test_distance.json: a fence receding to the horizon, a checker of alpha 1 and 0.
// Close by, every filter cuts the same holes; far away a mip-mapped filter reads the squares'
// average (alpha near 1/2), as a GPU's alpha test does, where nearest keeps 0 or 1.
TEST(TransparencyScenes, TheAlphaTestReadsAlphaThroughTheFramesTextureFilter) {
  const Loaded s("alpha_test_distance");
  const Scene& scene = s.scene;
  const ScreenScene& screen = s.screen;
  const auto cut = [&](const std::string& filter, const std::string& cutoff) {
    Recipe r;
    r.set(Stage::shading, "unlit");
    r.set(Stage::filter, filter);
    r.set(Stage::transparency, "opaque:alpha-test=" + cutoff);
    return render_frame(scene, screen, r).counters.get("transparency/fragments_cut");
  };
  const double nearest_low = cut("nearest", "0.3"), nearest_high = cut("nearest", "0.7");
  const double trilinear_low = cut("trilinear", "0.3"), trilinear_high = cut("trilinear", "0.7");
  // nearest reads 0 or 1: the two cut-offs cut the same fragments.
  EXPECT_EQ(nearest_low, nearest_high);
  EXPECT_GT(nearest_low, 1000.0);
  // trilinear's averaged alpha passes 0.3 and fails 0.7 in the distance.
  EXPECT_LT(trilinear_low, 0.9 * nearest_low);
  EXPECT_GT(trilinear_high, 1.1 * nearest_high);
}

TEST(TransparencyScenes, AlphaOfAProceduralTextureIsCheckedOnLoad) {
  const std::string head = R"({"textures": [{"name": "t", "procedural": "checker", )";
  const std::string tail =
      R"(}], "polygons": [{"vertices": [[0,0,0],[1,0,0],[0,1,0]], "uvs": [[0,0],[1,0],[0,1]], "texture": "t"}]})";
  EXPECT_NO_THROW(parse_scene(head + R"("alpha_a": 1, "alpha_b": 0)" + tail, "alpha.json", "."));
  try {
    parse_scene(head + R"("alpha_b": 1.5)" + tail, "alpha.json", ".");
    ADD_FAILURE() << "alpha 1.5 accepted";
  } catch (const SceneError& e) {
    EXPECT_NE(std::string(e.what()).find("alpha_b"), std::string::npos) << e.what();
  }
}

TEST(TransparencyFamily, BadChoicesAreClearErrors) {
  Recipe r;
  EXPECT_THROW(r.set(Stage::transparency, "glass"), UsageError);
  EXPECT_THROW(r.set(Stage::transparency, "filtered:order=sideways"), UsageError);
  EXPECT_THROW(r.set(Stage::transparency, "filtered:max-layers=0"), UsageError);
  EXPECT_THROW(r.set(Stage::transparency, "filtered:max-layers=257"), UsageError);
  EXPECT_THROW(r.set(Stage::transparency, "opaque:alpha-test=2"), UsageError);
  EXPECT_THROW(r.set(Stage::transparency, "opaque:order=painter"), UsageError)
      << "opaque has no order";
  r.set(Stage::transparency, "filtered:order=depth-peeling:max-layers=3");
  EXPECT_EQ(reference_recipe(r).get(Stage::transparency), "filtered:order=a-buffer:max-layers=256");
}

}  // namespace
}  // namespace cgw
