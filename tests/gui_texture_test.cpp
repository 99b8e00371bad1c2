// The texture family in a pane: its filters are the texture registry's, its texels, counters and
// error are what run_texture_experiment() gives for the same scene and filter, its image is
// render_frame()'s, its views, a scene without textures, and `workbench screenshot` with texture
// panes.
#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>
#include <set>

#include "frame/pane_model.h"
#include "gui/scatter_plot.h"
#include "gui/summary_table.h"
#include "gui/views.h"
#include "io/image_io.h"
#include "measure/image_measure.h"
#include "measure/visualize.h"
#include "scene/scene_loader.h"
#include "texture/registry.h"
#include "texture/texture_experiment.h"
#include "workbench_runner.h"

namespace {

namespace fs = std::filesystem;
using namespace cgw;
using namespace cgw::gui;

const fs::path kScenes = fs::path(CGW_SOURCE_DIR) / "scenes";
constexpr std::size_t kMinPanePixels = 3000;
constexpr std::uint32_t kDarkest = 96;  // channel values below this are also the window's own

std::shared_ptr<const PaneOutput> run_spec(const std::string& spec_text, const Scene& scene,
                                           std::uint64_t version, int repeat = 1,
                                           const Recipe& recipe = {}) {
  const PaneSpec spec = parse_pane_spec(spec_text);
  PaneRequest request;
  request.recipe = recipe;
  request.algorithm = spec.algorithm;
  request.options = spec.options;
  request.scene_version = version;
  request.repeat = repeat;
  const std::atomic<bool> cancel{false};
  return cgw::run_pane(scene, *spec.family, request, cancel);
}

std::shared_ptr<const PaneOutput> run_texture_pane(const std::string& spec, const Scene& scene,
                                                   std::uint64_t version) {
  auto out = run_spec(spec, scene, version);
  if (!out || !out->texture_truth) throw std::runtime_error("not a texture output: " + spec);
  return out;
}

std::uint32_t pack(const Rgb8& c) {
  return std::uint32_t(c.r) << 16 | std::uint32_t(c.g) << 8 | c.b;
}

TEST(GuiTextureFamily, OffersEveryRegisteredFilterWithItsOptions) {
  const PaneFamily* family = find_pane_family("texture");
  ASSERT_NE(family, nullptr);
  EXPECT_EQ(family->stage, Stage::filter);
  std::vector<StageAlgorithm> entries = stage_algorithms(family->stage);
  ASSERT_FALSE(entries.empty());
  EXPECT_EQ(entries.front().name, "scene") << "each polygon's own filter, first";
  entries.erase(entries.begin());
  const auto& registered = TextureFilterRegistry::instance().all();
  ASSERT_EQ(entries.size(), registered.size());
  for (std::size_t k = 0; k < entries.size(); ++k) {
    EXPECT_EQ(entries[k].name, registered[k].name);
    EXPECT_EQ(entries[k].summary, registered[k].summary);
    ASSERT_EQ(entries[k].options.size(), registered[k].options.size());
    for (std::size_t o = 0; o < entries[k].options.size(); ++o) {
      EXPECT_EQ(entries[k].options[o].name, registered[k].options[o].name);
    }
    EXPECT_FALSE(entries[k].is_reference) << "the truth is the reference, not a filter";
  }
}

TEST(GuiTextureFamily, PaneSpecsNameTheFamilyFilterAndOptions) {
  const PaneSpec spec = parse_pane_spec("texture/aniso:max-aniso=4");
  EXPECT_EQ(spec.family, find_pane_family("texture"));
  EXPECT_EQ(spec.stage, Stage::filter);
  EXPECT_EQ(spec.algorithm, "aniso");
  EXPECT_EQ(spec.options.at("max-aniso"), "4");
  EXPECT_EQ(parse_pane_spec("texture/trilinear").family, find_pane_family("texture"));
  EXPECT_THROW(parse_pane_spec("texture/zbuffer"), UsageError);
  EXPECT_THROW(parse_pane_spec("texture/aniso:no-such-option=1"), UsageError);
}

TEST(GuiTextureFamily, PaneShowsWhatTheTextureExperimentComputes) {
  const Scene scene = load_scene(kScenes / "texture_checker_horizon.json");
  const std::uint64_t version = new_scene_version();
  for (const std::string filter : {"trilinear", "aniso:max-aniso=4", "ewa"}) {
    SCOPED_TRACE(filter);
    const auto out = run_texture_pane("texture/" + filter, scene, version);
    ASSERT_TRUE(out->failure.empty()) << out->failure;
    const TextureExperiment e = run_texture_experiment(scene, parse_texture_choices(filter));
    ASSERT_EQ(e.results.size(), 1u);
    const TextureResult& r = e.results.front();
    EXPECT_EQ(out->label, filter);
    ASSERT_EQ(out->width, e.truth.width);
    ASSERT_EQ(out->height, e.truth.height);
    ASSERT_TRUE(out->frame && out->frame->textured);
    EXPECT_EQ(out->frame->textured->color, r.frame.color);
    // The image is the frame's: unlit, the texels where textured and the sky elsewhere.
    EXPECT_EQ(out->image.pixels, encode_srgb(r.frame.color, r.frame.width, r.frame.height).pixels);
    EXPECT_EQ(out->image.pixels, out->frame->image().pixels);
    EXPECT_EQ(out->layers.at(0).values, r.frame.fetches);
    EXPECT_EQ(out->layers.at(1).values, lod_codes(r.frame));
    // The error: the experiment's measures in the table, its per-pixel error in the error view.
    EXPECT_DOUBLE_EQ(out->counters.get("error/rmse"), r.error.rmse);
    EXPECT_DOUBLE_EQ(out->counters.get("error/psnr_db"), r.error.psnr_db);
    EXPECT_DOUBLE_EQ(out->counters.get("error/ssim"), r.error.ssim);
    EXPECT_DOUBLE_EQ(out->counters.get("texture/texel_fetches_per_sample"),
                     r.frame.counters.get("texture/texel_fetches_per_sample"));
    EXPECT_DOUBLE_EQ(out->counters.get("texture/memory_bytes"),
                     r.frame.counters.get("texture/memory_bytes"));
    std::vector<float> expected = pixel_errors(r.frame.color, e.truth.color);
    float largest = 0.0f;
    for (std::size_t k = 0; k < expected.size(); ++k) {
      if (!e.truth.textured[k]) expected[k] = 0.0f;
      largest = std::max(largest, expected[k]);
    }
    EXPECT_EQ(out->error, expected);
    EXPECT_FLOAT_EQ(error_max(*out), static_cast<float>(r.error.max_error));
    EXPECT_EQ(out->reference, "truth: closed-form checker");
    EXPECT_GT(out->pixels_differing, 0u) << "no filter matches the truth at the horizon";
    // The error view: the filter's luma minus the truth's, signed, beyond one 8-bit step.
    std::vector<float> signed_expected = signed_luma_errors(r.frame.color, e.truth.color);
    std::uint64_t beyond = 0;
    for (std::size_t k = 0; k < signed_expected.size(); ++k) {
      if (!e.truth.textured[k]) signed_expected[k] = 0.0f;
      beyond += beyond_threshold(signed_expected[k], 1.0 / 255.0);
    }
    EXPECT_EQ(out->signed_error, signed_expected);
    const View error = make_view(*out, {ViewMode::error, "", 0, 0.0f, nullptr, 1});
    EXPECT_EQ(error.pixels_marked, beyond);
    EXPECT_EQ(error.image.width, out->width);
    ASSERT_TRUE(error.bar);
    EXPECT_TRUE(
        std::any_of(error.bar->ticks.begin(), error.bar->ticks.end(),
                    [](const ColorBar::Tick& t) { return t.label == "0" && t.position == 0.5; }))
        << "a diverging bar, 0 in the middle";
  }
}

TEST(GuiTextureFamily, HeatAndDiffViewsWork) {
  const Scene scene = load_scene(kScenes / "texture_checker_horizon.json");
  const std::uint64_t version = new_scene_version();
  const auto nearest = run_texture_pane("texture/nearest", scene, version);
  const auto ewa = run_texture_pane("texture/ewa", scene, version);
  EXPECT_EQ(nearest->texture_truth, ewa->texture_truth) << "one truth per scene version";
  const View heat =
      make_view(*ewa, {ViewMode::heat, "level of detail (tenths, +1)", 0, 0.0f, nullptr, 1});
  EXPECT_NE(heat.caption.find("level of detail"), std::string::npos) << heat.caption;
  const View diff = make_view(*nearest, {ViewMode::diff, "", 0, 0.0f, ewa.get(), 1});
  EXPECT_GT(diff.pixels_marked, 0u) << diff.caption;
  const View same = make_view(*nearest, {ViewMode::diff, "", 0, 0.0f, nearest.get(), 1});
  EXPECT_EQ(same.pixels_marked, 0u);
  EXPECT_FALSE(nearest->probe(10, 10).empty());
  EXPECT_TRUE(nearest->probe(-1, 10).empty());
}

TEST(GuiTextureFamily, ALitRecipeLightsTheImageButTheErrorIsStillTheFiltersTexels) {
  const Scene scene = load_scene(kScenes / "texture_checker_horizon.json");
  const std::uint64_t version = new_scene_version();
  const auto unlit = run_texture_pane("texture/trilinear", scene, version);
  Recipe recipe;
  recipe.set(Stage::shading, "phong");
  const auto lit = run_spec("texture/trilinear", scene, version, 1, recipe);
  ASSERT_TRUE(lit && lit->failure.empty());
  EXPECT_EQ(lit->label, "trilinear / shading phong");
  EXPECT_NE(lit->image.pixels, unlit->image.pixels) << "lit by the headlight";
  EXPECT_EQ(lit->error, unlit->error);
  EXPECT_EQ(lit->pixels_differing, unlit->pixels_differing);
  EXPECT_EQ(lit->texture_truth, unlit->texture_truth);
  EXPECT_EQ(lit->layers.at(0).name, "texel fetches");
}

TEST(GuiTextureFamily, SummaryMarksTheHighestPsnrAndSsimAndTheLowestRmse) {
  const Scene scene = load_scene(kScenes / "texture_checker_horizon.json");
  const std::uint64_t version = new_scene_version();
  const auto nearest = run_texture_pane("texture/nearest", scene, version);
  const auto ewa = run_texture_pane("texture/ewa", scene, version);
  ASSERT_LT(ewa->counters.get("error/rmse"), nearest->counters.get("error/rmse"));
  const std::vector<SummaryRow> rows = summary_rows({nearest.get(), ewa.get()});
  int checked = 0;
  for (const SummaryRow& row : rows) {
    if (row.name == "error/rmse" || row.name == "error/psnr_db" || row.name == "error/ssim") {
      EXPECT_EQ(row.best, (std::vector<bool>{false, true})) << row.name;
      ++checked;
    }
  }
  EXPECT_EQ(checked, 3);
}

TEST(GuiTextureFamily, SummaryPutsRmseRightAfterTimeAndCountsPixelsBeyondOneStep) {
  const Scene scene = load_scene(kScenes / "texture_checker_horizon.json");
  const std::uint64_t version = new_scene_version();
  const auto nearest = run_texture_pane("texture/nearest", scene, version);
  const auto ewa = run_texture_pane("texture/ewa", scene, version);
  const std::vector<SummaryRow> rows = summary_rows({nearest.get(), ewa.get()});
  ASSERT_GE(rows.size(), 3u);
  EXPECT_EQ(rows[1].name, "error/rmse");
  EXPECT_EQ(rows[1].best, (std::vector<bool>{false, true}))
      << "ewa, not nearest, is the better filter";
  EXPECT_EQ(rows[2].name, "pixels beyond one step");
  EXPECT_EQ(std::count_if(rows.begin(), rows.end(),
                          [](const SummaryRow& r) { return r.name == "error/rmse"; }),
            1);
}

TEST(GuiTextureFamily, SummaryAndPlotRankByTheChosenMeasure) {
  const Scene scene = load_scene(kScenes / "texture_checker_horizon.json");
  const std::uint64_t version = new_scene_version();
  const auto nearest = run_texture_pane("texture/nearest", scene, version);
  const auto ewa = run_texture_pane("texture/ewa", scene, version);
  const std::vector<const PaneOutput*> panes{nearest.get(), ewa.get()};
  ASSERT_LT(nearest->pixels_differing, ewa->pixels_differing)
      << "the count of differing pixels favours nearest on the checker's edges";
  for (ImageMeasure m : kImageMeasures) {
    SCOPED_TRACE(std::string(to_string(m)));
    const std::vector<SummaryRow> rows = summary_rows(panes, m);
    ASSERT_GE(rows.size(), 3u);
    EXPECT_EQ(rows[1].name, measure_counter(m)) << "the ranked measure comes right after time";
    EXPECT_EQ(rows[1].best, (std::vector<bool>{false, true})) << "ewa is the better filter";
    EXPECT_EQ(rows[2].name, "pixels beyond one step");
    EXPECT_EQ(rows[2].best, (std::vector<bool>{false, false})) << "shown, not ranked";
    const PaneErrors plot = pane_errors(panes, m);
    ASSERT_TRUE(plot.by_measure);
    EXPECT_EQ(plot.axis.higher_is_better, higher_is_better(m));
    EXPECT_NE(plot.axis.caption.find(measure_caption(m)), std::string::npos);
    ASSERT_EQ(plot.values.size(), 2u);
    EXPECT_EQ(plot.values[0], nearest->counters.get(measure_counter(m)));
    EXPECT_EQ(plot.values[1], ewa->counters.get(measure_counter(m)));
    std::vector<ScatterPoint> points;
    for (std::size_t k = 0; k < 2; ++k)
      points.push_back({"p", "s", 1.0 + double(k), *plot.values[k], false, {}});
    // ewa is slower but better: both on the front, whichever measure ranks them.
    EXPECT_EQ(pareto_front(points, plot.axis.higher_is_better), (std::vector<std::size_t>{0, 1}));
  }
}

TEST(GuiTextureFamily, SignedDiffMarksOnlyWhatIsBeyondTheThresholdNotEveryEdge) {
  const Scene scene = load_scene(kScenes / "texture_checker_horizon.json");
  const std::uint64_t version = new_scene_version();
  const auto trilinear = run_texture_pane("texture/trilinear", scene, version);
  const auto aniso = run_texture_pane("texture/aniso", scene, version);
  std::uint64_t any_difference = 0;
  for (std::size_t k = 0; k < trilinear->identity.size(); ++k)
    any_difference += trilinear->identity[k] != aniso->identity[k];
  const View one = make_view(*trilinear, {ViewMode::diff, "", 0, 0.0f, aniso.get(), 1});
  const View none = make_view(*trilinear, {ViewMode::diff, "", 0, 0.0f, aniso.get(), 0});
  const View eight = make_view(*trilinear, {ViewMode::diff, "", 0, 0.0f, aniso.get(), 8});
  EXPECT_LE(none.pixels_marked, any_difference);
  EXPECT_LT(one.pixels_marked, none.pixels_marked);
  EXPECT_LT(eight.pixels_marked, one.pixels_marked);
  EXPECT_GT(eight.pixels_marked, 0u);
  ASSERT_TRUE(one.bar);
  // Both signs are there: trilinear blurs, so it is darker than aniso in some places and
  // brighter in others; the pixels within the threshold show the image, dimmed.
  std::size_t bluer = 0, redder = 0;
  const std::vector<float> d = signed_luma_differences(trilinear->image, aniso->image);
  for (std::size_t k = 0; k < d.size(); ++k) {
    const Rgb8 c = one.image.pixels[k];
    if (!beyond_threshold(d[k], 1.0 / 255.0)) {
      const Rgb8 p = trilinear->image.pixels[k];
      EXPECT_EQ(pack(c),
                pack(Rgb8{std::uint8_t(p.r / 4), std::uint8_t(p.g / 4), std::uint8_t(p.b / 4)}));
      continue;
    }
    (d[k] < 0 ? bluer : redder) += 1;
    if (d[k] < 0) {
      EXPECT_GT(c.b, c.r);
    } else {
      EXPECT_GT(c.r, c.b);
    }
  }
  EXPECT_GT(bluer, 0u);
  EXPECT_GT(redder, 0u);
}

TEST(GuiTextureFamily, TexelFetchesAreOnALogScaleWithTheirColourBar) {
  const Scene scene = load_scene(kScenes / "texture_checker_horizon.json");
  const std::uint64_t version = new_scene_version();
  const auto nearest = run_texture_pane("texture/nearest", scene, version);
  const auto trilinear = run_texture_pane("texture/trilinear", scene, version);
  const auto ewa = run_texture_pane("texture/ewa", scene, version);
  const std::uint32_t shared = layer_max(*ewa, "texel fetches");
  ASSERT_GT(shared, 100u);
  const View a = make_view(*nearest, {ViewMode::heat, "texel fetches", shared, 0.0f, nullptr, 1});
  const View b = make_view(*trilinear, {ViewMode::heat, "texel fetches", shared, 0.0f, nullptr, 1});
  ASSERT_TRUE(a.bar);
  EXPECT_NE(a.bar->title.find("log scale"), std::string::npos);
  // A textured pixel where trilinear reads 8 texels and nearest 1: apart on the log scale.
  const std::vector<std::uint8_t>& textured = nearest->texture_truth->truth.textured;
  std::size_t apart = 0, compared = 0;
  for (std::size_t k = 0; k < textured.size(); ++k) {
    if (!textured[k] || trilinear->layers[0].values[k] != 8) continue;
    ++compared;
    const Rgb8 p = a.image.pixels[k], q = b.image.pixels[k];
    apart += std::abs(p.r - q.r) + std::abs(p.g - q.g) + std::abs(p.b - q.b) > 100;
  }
  ASSERT_GT(compared, 1000u);
  EXPECT_EQ(apart, compared);
}

TEST(GuiTextureFamily, SceneWithoutTexturesGivesAMessageNotACrash) {
  const Scene scene = load_scene(kScenes / "default.json");
  const auto out = run_spec("texture/trilinear", scene, new_scene_version());
  ASSERT_NE(out, nullptr);
  EXPECT_EQ(out->failure, kNoTexturesMessage);
  EXPECT_EQ(out->label, "trilinear");
}

// `workbench screenshot` with two texture panes, found by the colours of their own images.
std::size_t count_colours(const Image8& image, int x0, int x1,
                          const std::set<std::uint32_t>& colours) {
  std::size_t n = 0;
  for (int y = 0; y < image.height; ++y) {
    for (int x = x0; x < x1; ++x) n += colours.count(pack(image.at(x, y)));
  }
  return n;
}

class GuiTextureScreenshot : public cgw::test::WorkbenchTest {};

TEST_F(GuiTextureScreenshot, DrawsBothTexturePanes) {
  const fs::path scene_file = kScenes / "texture_checker_horizon.json";
  const cgw::test::Outcome o = cgw::test::run_workbench(
      "screenshot --scene " + cgw::test::shipped_scene("texture_checker_horizon.json") +
      " --panes texture/nearest,texture/ewa --out " + path("texture.png") + " --size 1000x700");
  ASSERT_EQ(o.exit_code, 0) << o.output;
  const Image8 image = read_png(dir_ / "texture.png");
  ASSERT_EQ(image.width, 1000);
  ASSERT_EQ(image.height, 700);
  const Scene scene = load_scene(scene_file);
  const TextureExperiment e = run_texture_experiment(scene, parse_texture_choices("nearest,ewa"));
  std::set<std::uint32_t> nearest, ewa;
  for (std::size_t k = 0; k < e.truth.textured.size(); ++k) {
    if (!e.truth.textured[k]) continue;  // the sky is the same in both
    nearest.insert(pack(linear_to_srgb8(e.results[0].frame.color[k])));
    ewa.insert(pack(linear_to_srgb8(e.results[1].frame.color[k])));
  }
  // EWA's greys that nearest never gives; dark ones left out, they are the window's colours too.
  std::set<std::uint32_t> ewa_only;
  for (std::uint32_t c : ewa) {
    const bool dark =
        ((c >> 16) & 0xFFu) < kDarkest && ((c >> 8) & 0xFFu) < kDarkest && (c & 0xFFu) < kDarkest;
    if (nearest.count(c) == 0 && !dark) ewa_only.insert(c);
  }
  EXPECT_GT(count_colours(image, 0, 500, nearest), kMinPanePixels) << "left pane: nearest";
  EXPECT_GT(count_colours(image, 500, 1000, ewa_only), kMinPanePixels)
      << "right pane: ewa's own colours";
  EXPECT_GT(count_colours(image, 500, 1000, ewa_only), 4 * count_colours(image, 0, 500, ewa_only))
      << "ewa's filtered greys are in its own pane";
}

}  // namespace
