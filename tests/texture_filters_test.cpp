// The texture filters against oracles that do not trust them: exact sums, closed-form averages,
// the supersampled truth, and the measured error ordering on the shipped horizon scene.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdint>
#include <cstring>
#include <map>

#include "common/vector_clones.h"
#include "scene/scene_loader.h"
#include "test_scenes.h"
#include "texture/mip_pyramid.h"
#include "texture/registry.h"
#include "texture/summed_area_table.h"
#include "texture/surface_mapping.h"
#include "texture/texture_experiment.h"
#include "texture/texture_source.h"

namespace cgw {
namespace {

std::uint32_t code_at(int i, int j) {
  std::uint32_t x =
      static_cast<std::uint32_t>(i) * 73856093U ^ static_cast<std::uint32_t>(j) * 19349663U;
  x ^= x >> 13;
  x *= 0x5bd1e995U;
  return (x ^ (x >> 15)) & 255U;
}

double brute_sum(int x0, int y0, int x1, int y1) {
  double s = 0;
  for (int j = y0; j < y1; ++j) {
    for (int i = x0; i < x1; ++i) s += code_at(i, j);
  }
  return s;
}

TEST(TextureSat, IntegerTableIsExactFor8BitTexturesOf8192Squared) {
  constexpr int kSide = 8192;
  const SummedAreaTable<std::uint64_t> sat(
      kSide, kSide, 1, [](int i, int j, int) { return static_cast<std::uint64_t>(code_at(i, j)); });
  // Small rectangles far from the origin: the corner sums there are ~8.6e9.
  for (const auto& [x0, y0] : {std::pair{8185, 8180}, std::pair{4000, 8190}, std::pair{0, 0}}) {
    const double expected = brute_sum(x0, y0, x0 + 3, y0 + 2);
    EXPECT_EQ(static_cast<double>(sat.rectangle_sum(x0, y0, x0 + 3, y0 + 2, 0)), expected)
        << x0 << "," << y0;
  }
  EXPECT_EQ(static_cast<double>(sat.rectangle_sum(0, 0, kSide, kSide, 0)),
            static_cast<double>(sat.at(kSide, kSide, 0)));
}

TEST(TextureSat, Float32TableIsNotEnoughAt4096Squared) {
  constexpr int kSide = 4096;
  const SummedAreaTable<float> sat(kSide, kSide, 1,
                                   [](int i, int j, int) { return float(code_at(i, j)); });
  // The average of a 2x2 rectangle near the far corner must be within half a code; float32's
  // 24-bit mantissa at sums of ~2e9 has a spacing of 256 codes.
  double worst = 0;
  for (int k = 0; k < 16; ++k) {
    const int x0 = kSide - 40 + k, y0 = kSide - 20;
    const double exact = brute_sum(x0, y0, x0 + 2, y0 + 2) / 4;
    const double from_float =
        static_cast<double>(sat.at(x0 + 2, y0 + 2, 0) - sat.at(x0, y0 + 2, 0) -
                            sat.at(x0 + 2, y0, 0) + sat.at(x0, y0, 0)) /
        4;
    worst = std::max(worst, std::abs(from_float - exact));
  }
  EXPECT_GT(worst, 0.5);
}

Texture checker(int side, int cells, WrapMode wrap = WrapMode::repeat) {
  TextureDesc d;
  d.procedural = ProceduralKind::checker;
  d.width = d.height = side;
  d.cells = cells;
  d.sampling.wrap_s = d.sampling.wrap_t = wrap;
  return make_texture(d, "test");
}

std::unique_ptr<TextureFilter> make(const std::string& name, const Texture& t,
                                    OptionValues o = {}) {
  const TextureFilterInfo& info = TextureFilterRegistry::instance().get(name);
  return info.create(resolve_options(info.name, info.options, o), t);
}

TEST(TextureSat, RepeatedRectangleAcrossTheEdgeAveragesThePeriodicTexture) {
  const Texture t = checker(16, 4);  // squares of 4 texels, mean 0.5
  const auto sat = make("sat", t);
  SampleCounters c;
  // A footprint 3 texture widths wide centred on the u = 0 seam: exactly 3 periods in u.
  const glm::vec4 v = sat->sample({{0.0, 0.5}, {3.0, 0.0}, {0.0, 8.0 / 16}}, c);
  EXPECT_NEAR(v.r, 0.5f, 1e-6);
}

TEST(TextureSat, FarOutFootprintsSumAsTheSameOnesNearTheOriginAndNaNStaysFinite) {
  const Texture t = checker(16, 4);
  const auto sat = make("sat", t);
  SampleCounters c;
  // A footprint 2.3 texels wide at u = 0.3, and the same a million and 2^25 periods further on
  // (2^29 texels): the integer sums are exact, so the averages are the same bits.
  const Footprint near{{0.3, 0.45}, {2.3 / 16, 0.0}, {0.0, 1.7 / 16}};
  const glm::vec4 a = sat->sample(near, c);
  for (double periods : {1e6, 33554432.0, -1e6}) {
    Footprint far = near;
    far.uv += glm::dvec2(periods, -periods);
    const glm::vec4 b = sat->sample(far, c);
    EXPECT_EQ(a, b) << periods;
  }
  // Beyond 2^30 texels, and for NaN, the corners are held at the limit instead of overflowing.
  for (const Footprint& f : {Footprint{{3e12, -2e15}, {0.2, 0.0}, {0.0, 0.2}},
                             Footprint{{std::nan(""), 0.5}, {std::nan(""), 0.0}, {0.0, 0.2}}}) {
    const glm::vec4 v = sat->sample(f, c);
    EXPECT_TRUE(std::isfinite(v.r) && v.r >= 0.0f && v.r <= 1.0f) << v.r;
  }
}

TEST(TextureMipmap, BoxLevelsAverageLightAndTheGammaIgnorantBuildDarkens) {
  const Texture t = checker(8, 8);  // one-texel squares of white and black
  const auto correct = build_mip_levels(t, {MipKernel::box, true});
  const auto ignorant = build_mip_levels(t, {MipKernel::box, false});
  ASSERT_EQ(correct.size(), 4u);  // 8, 4, 2, 1
  EXPECT_FLOAT_EQ(correct[1].at(0, 0).r, 0.5f);
  // Averaging the codes 0 and 1 gives code 0.5, which decodes to linear 0.214.
  EXPECT_NEAR(ignorant[1].at(0, 0).r, 0.2140f, 1e-3);
  EXPECT_NEAR(correct[3].at(0, 0).r, 0.5f, 1e-6);
}

TEST(TextureMipmap, NpotLevelsHaveOpenGLSizesAndEveryKernelKeepsAConstant) {
  TextureDesc d;
  d.procedural = ProceduralKind::checker;
  d.width = 13;
  d.height = 5;
  d.color_a = d.color_b = glm::vec3(0.3f);
  const Texture t = make_texture(d, "test");
  for (MipKernel k : {MipKernel::box, MipKernel::gauss, MipKernel::lanczos}) {
    const auto levels = build_mip_levels(t, {k, true});
    ASSERT_EQ(levels.size(), 4u);  // 13x5, 6x2, 3x1, 1x1
    EXPECT_EQ(levels[1].width, 6);
    EXPECT_EQ(levels[1].height, 2);
    EXPECT_EQ(levels[2].width, 3);
    EXPECT_EQ(levels[2].height, 1);
    for (const TextureLevel& l : levels) {
      for (const glm::vec4& v : l.texels) EXPECT_NEAR(v.r, 0.3f, 1e-5) << to_string(k);
    }
  }
}

TEST(TextureMemory, MipmapsCostAThirdMoreRipmapsAboutFourTimes) {
  const Texture t = checker(256, 8);
  const double base = static_cast<double>(t.base().bytes());
  const double mip = static_cast<double>(make("trilinear", t)->memory_bytes()) / base;
  const double rip = static_cast<double>(make("ripmap", t)->memory_bytes()) / base;
  EXPECT_NEAR(mip, 4.0 / 3.0, 0.001);
  EXPECT_GT(rip, 3.9);
  EXPECT_LT(rip, 4.0);
  EXPECT_GT(make("sat", t)->memory_bytes(), t.base().bytes());
  EXPECT_EQ(make("bilinear", t)->memory_bytes(), t.base().bytes());
}

TEST(TextureFilters, CombineFunctionsFollowTheirDefinitions) {
  const glm::vec3 surface(0.5f, 1.0f, 0.2f);
  const glm::vec4 texel(0.4f, 0.6f, 0.8f, 0.25f);
  EXPECT_EQ(combine(TextureCombine::replace, surface, texel), glm::vec3(0.4f, 0.6f, 0.8f));
  const glm::vec3 modulate = combine(TextureCombine::modulate, surface, texel);
  EXPECT_NEAR(modulate.r, 0.2f, 1e-6);
  EXPECT_NEAR(modulate.b, 0.16f, 1e-6);
  const glm::vec3 decal = combine(TextureCombine::decal, surface, texel);
  EXPECT_NEAR(decal.r, 0.75f * 0.5f + 0.25f * 0.4f, 1e-6);
}

// An orthographic view of a square where each pixel covers exactly 4x4 texels of a checker with
// squares of 2 texels: every pixel's exact average is 0.5, and every filter that averages its
// footprint correctly must say so.
Scene four_to_one(int cells) {
  Scene s2 = test::pixel_scene(16, 16);
  s2.textures.push_back({});
  TextureDesc& d = s2.textures.back();
  d.name = "c";
  d.origin = "textures[0]";
  d.procedural = ProceduralKind::checker;
  d.width = d.height = 64;
  d.cells = cells;
  test::add_window_polygon(s2, {{0, 0}, {16, 0}, {16, 16}, {0, 16}});
  Polygon& p = s2.polygons.back();
  p.uvs = {{0, 0}, {1, 0}, {1, 1}, {0, 1}};
  p.texture = 0;
  p.texture_name = "c";
  return s2;
}

// aniso's step 3, against trilinear lookups that it does not share code with: a footprint of
// 12 x 3 texels gets N = 4 probes at lambda = log2 3 (two levels blended), spaced along the
// major axis, averaged with equal weights. aniso sums each level over the probes and blends the
// sums once, which must be the same average as blending each probe (within float rounding).
TEST(TextureAniso, AveragesItsProbesAlongTheMajorAxisWithEqualWeights) {
  const Texture t = checker(64, 16);
  const auto aniso = make("aniso", t);
  const auto trilinear = make("trilinear", t);
  const double texel = 1.0 / 64.0;
  for (const glm::dvec2 uv :
       {glm::dvec2(0.3, 0.4), glm::dvec2(0.61, 0.07), glm::dvec2(-2.2, 5.3)}) {
    for (const bool major_along_x : {true, false}) {
      Footprint f;
      f.uv = uv;
      const glm::dvec2 major =
          major_along_x ? glm::dvec2(12 * texel, 0.0) : glm::dvec2(0.0, 12 * texel);
      const glm::dvec2 minor =
          major_along_x ? glm::dvec2(0.0, 3 * texel) : glm::dvec2(3 * texel, 0.0);
      f.duv_dx = major_along_x ? major : minor;
      f.duv_dy = major_along_x ? minor : major;
      SampleCounters c;
      const glm::vec4 got = aniso->sample(f, c);
      EXPECT_EQ(c.probes, 4u);
      EXPECT_EQ(c.fetches.texels, 32u);  // four trilinear probes of two bilinear lookups
      EXPECT_NEAR(c.lod, std::log2(3.0), 1e-6);
      glm::vec4 expected(0.0f);
      for (int k = 0; k < 4; ++k) {
        Footprint probe;  // an isotropic footprint of 3 texels: trilinear's lambda is log2 3 too
        probe.uv = uv + major * ((k + 0.5) / 4.0 - 0.5);
        probe.duv_dx = glm::dvec2(3 * texel, 0.0);
        probe.duv_dy = glm::dvec2(0.0, 3 * texel);
        SampleCounters unused;
        expected += trilinear->sample(probe, unused) / 4.0f;
      }
      for (int ch = 0; ch < 4; ++ch)
        EXPECT_NEAR(got[ch], expected[ch], 1e-5) << uv.x << "," << uv.y << " ch " << ch;
    }
  }
}

// With max-aniso 1 there is one probe at the sample point and the major axis picks the level:
// trilinear at the same footprint.
TEST(TextureAniso, OneProbeIsTrilinear) {
  const Texture t = checker(64, 16);
  const auto aniso = make("aniso", t, {{"max-aniso", "1"}});
  const auto trilinear = make("trilinear", t);
  for (const double major_texels : {0.5, 1.7, 5.0, 12.0, 40.0}) {
    Footprint f;
    f.uv = glm::dvec2(0.37, 0.52);
    f.duv_dx = glm::dvec2(major_texels / 64.0, 0.0);
    f.duv_dy = glm::dvec2(0.0, 1.0 / 64.0);
    SampleCounters ca, ct;
    const glm::vec4 a = aniso->sample(f, ca), tri = trilinear->sample(f, ct);
    EXPECT_EQ(ca.probes, 1u);
    EXPECT_EQ(ca.fetches.texels, ct.fetches.texels) << major_texels;
    for (int ch = 0; ch < 4; ++ch)
      EXPECT_NEAR(a[ch], tri[ch], 1e-6) << major_texels << " ch " << ch;
  }
}

TEST(TextureTruth, AnExactFourToOneMinificationAveragesToTheClosedForm) {
  const Scene scene = four_to_one(32);  // squares of 2 texels, pixels of 4x4 texels
  const TextureExperiment e = run_texture_experiment(scene, parse_texture_choices("all"), 16, 1);
  std::size_t textured = 0;
  for (std::size_t k = 0; k < e.truth.color.size(); ++k) {
    if (!e.truth.textured[k]) continue;
    ++textured;
    EXPECT_NEAR(e.truth.color[k].g, 0.5f, 1e-3) << k;
  }
  EXPECT_EQ(textured, 256u);
  for (const TextureResult& r : e.results) {
    const bool averages = r.choice.filter != "nearest" && r.choice.filter != "bilinear";
    if (averages) {
      EXPECT_LT(r.error.max_error, 2.5 / 255) << r.choice.label;
    }
  }
}

TEST(TextureMapping, DerivativesMatchFiniteDifferencesAndVerticesKeepTheirUvs) {
  const Scene scene =
      load_scene(std::filesystem::path(CGW_SOURCE_DIR) / "scenes/texture_text_page.json");
  const ScreenScene screen = build_screen_scene(scene);
  ASSERT_EQ(screen.polygons.size(), 1u);
  const SurfaceMapping m(screen.view, scene.polygons[0], screen.polygons[0]);
  constexpr double h = 1e-4;
  for (const auto& [x, y] :
       {std::pair{160.5, 120.5}, std::pair{40.5, 150.5}, std::pair{300.5, 200.5}}) {
    const auto f = m.at(x, y);
    ASSERT_TRUE(f.has_value()) << x << "," << y;
    const glm::dvec2 ddx = (*m.uv_at(x + h, y) - *m.uv_at(x - h, y)) / (2 * h);
    const glm::dvec2 ddy = (*m.uv_at(x, y + h) - *m.uv_at(x, y - h)) / (2 * h);
    EXPECT_NEAR(f->duv_dx.x, ddx.x, 1e-7);
    EXPECT_NEAR(f->duv_dx.y, ddx.y, 1e-7);
    EXPECT_NEAR(f->duv_dy.x, ddy.x, 1e-7);
    EXPECT_NEAR(f->duv_dy.y, ddy.y, 1e-7);
  }
  // Perspective-correct: a straight line in uv (u = 0.5, the page's centre line) projects to a
  // straight screen line, x = 160 here by symmetry, whatever the depth.
  for (double y : {60.0, 120.0, 200.0}) {
    const auto uv = m.uv_at(160.0, y);
    if (uv) {
      EXPECT_NEAR(uv->x, 0.5, 1e-12);
    }
  }
  EXPECT_FALSE(m.at(40.5, 10.5).has_value());  // above the horizon the ray misses the plane
  // The far-left vertex (uv 0, 0), projected independently, maps back to its own uv.
  const glm::dvec3 w =
      clip_to_window(screen.view, screen.view.projection * screen.view.view *
                                      glm::dvec4(scene.polygons[0].vertices[3], 1.0));
  const auto vertex = m.uv_at(w.x, w.y);
  ASSERT_TRUE(vertex.has_value());
  EXPECT_NEAR(glm::length(*vertex - glm::dvec2(0, 0)), 0.0, 1e-9);
}

// The frame loop takes a row's footprints eight or four at a time (SurfaceMapping::row_footprints);
// they must be at()'s to the bit, and stop at the first pixel whose ray misses the plane. Both
// lane counts, where the CPU has eight.
TEST(TextureMapping, RowFootprintsAreAtsToTheBitAndStopWhereTheRayLeavesThePlane) {
  const Scene scene =
      load_scene(std::filesystem::path(CGW_SOURCE_DIR) / "scenes/texture_text_page.json");
  const ScreenScene screen = build_screen_scene(scene);
  ASSERT_EQ(screen.polygons.size(), 1u);
  const SurfaceMapping m(screen.view, scene.polygons[0], screen.polygons[0]);
  FootprintBuffer row(static_cast<std::size_t>(scene.image.width));
  std::size_t rows_cut = 0;
  for (const bool wide : {true, false}) {
    const WideLanesAllowed chosen(wide);
    SCOPED_TRACE(wide_lanes_enabled() ? "eight lanes" : "four lanes");
    for (int j = 0; j < scene.image.height; j += 7) {
      for (int i0 : {0, 3, 157}) {
        const std::size_t n = static_cast<std::size_t>(scene.image.width - i0);
        const std::size_t valid = m.row_footprints(i0, j + 0.5, n, row);
        ASSERT_LE(valid, n);
        for (std::size_t k = 0; k < valid; ++k) {
          const auto f = m.at(i0 + static_cast<double>(k) + 0.5, j + 0.5);
          ASSERT_TRUE(f.has_value()) << i0 << "+" << k << "," << j;
          const Footprint from_row = row.run(n)[k];
          ASSERT_EQ(std::memcmp(&*f, &from_row, sizeof(Footprint)), 0)
              << i0 << "+" << k << "," << j;
        }
        if (valid < n) {
          EXPECT_FALSE(m.at(i0 + static_cast<double>(valid) + 0.5, j + 0.5).has_value()) << j;
          ++rows_cut;
        }
      }
    }
  }
  EXPECT_GT(rows_cut, 0u);  // the page's plane reaches the horizon: some rows start past it
}

std::map<std::string, double> rmse_on(const std::string& scene_file, int supersample) {
  const Scene scene = load_scene(std::filesystem::path(CGW_SOURCE_DIR) / "scenes" / scene_file);
  const TextureExperiment e =
      run_texture_experiment(scene, parse_texture_choices("all"), supersample, 1);
  std::map<std::string, double> out;
  for (const TextureResult& r : e.results) out[r.choice.label] = r.error.rmse;
  return out;
}

TEST(TextureFilters, ErrorOrderingOnTheHorizonPlaneFollowsTheTheory) {
  const auto e = rmse_on("texture_checker_horizon.json", 12);
  EXPECT_LT(e.at("aniso"), e.at("trilinear"));
  EXPECT_LT(e.at("ewa"), e.at("trilinear"));
  EXPECT_LT(e.at("ripmap"), e.at("trilinear"));
  EXPECT_LT(e.at("trilinear"), e.at("bilinear"));
  EXPECT_LT(e.at("linear-mip-nearest"), e.at("nearest-mip-nearest"));
  EXPECT_LT(e.at("bilinear"), e.at("nearest"));
}

TEST(TextureFilters, RipmapAndSatLoseTheirEdgeWhenThePlaneIsRolled45Degrees) {
  const auto flat = rmse_on("texture_checker_horizon.json", 12);
  const auto rolled = rmse_on("texture_checker_roll45.json", 12);
  // Axis-aligned anisotropy helps on the flat view and not when rolled; aniso keeps a smaller
  // lead (0.81x trilinear against the closed-form truth, 0.33x on the flat view).
  EXPECT_LT(flat.at("ripmap") / flat.at("trilinear"), rolled.at("ripmap") / rolled.at("trilinear"));
  EXPECT_GT(rolled.at("ripmap"), 0.75 * rolled.at("trilinear"));
  EXPECT_GT(rolled.at("sat"), rolled.at("aniso"));
  EXPECT_LT(rolled.at("aniso"), 0.9 * rolled.at("trilinear"));
  EXPECT_LT(flat.at("aniso") / flat.at("trilinear"), rolled.at("aniso") / rolled.at("trilinear"));
}

TEST(TextureFilters, EveryFilterRunsOnEveryShippedTextureSceneAndCountsItsFetches) {
  for (const char* file :
       {"texture_checker_horizon.json", "texture_checker_roll225.json",
        "texture_checker_roll45.json", "texture_mip_levels.json", "texture_zone_plate.json",
        "texture_text_page.json", "texture_mesh.json"}) {
    const Scene scene = load_scene(std::filesystem::path(CGW_SOURCE_DIR) / "scenes" / file);
    const TextureExperiment e = run_texture_experiment(scene, parse_texture_choices("all"), 2, 1);
    // The colour-coded levels differ from the base level (the truth) on purpose.
    const bool levels_differ = std::string(file) == "texture_mip_levels.json";
    ASSERT_EQ(e.results.size(), TextureFilterRegistry::instance().all().size());
    for (const TextureResult& r : e.results) {
      EXPECT_GT(r.frame.counters.get("texture/samples"), 1000) << file << " " << r.choice.label;
      EXPECT_GE(r.frame.counters.get("texture/texel_fetches_per_sample"), 1.0)
          << file << " " << r.choice.label;
      EXPECT_TRUE(std::isfinite(r.error.rmse)) << file << " " << r.choice.label;
      if (!levels_differ) {
        EXPECT_LT(r.error.rmse, 0.5) << file << " " << r.choice.label;
      }
    }
  }
}

TEST(TextureFilters, EveryFilterGivesTheSameFrameOnTwoThreadsAsOnOne) {
  // Threads take rows in chunks; each pixel is still sampled once, by the same code.
  const Scene scene =
      load_scene(std::filesystem::path(CGW_SOURCE_DIR) / "scenes" / "texture_checker_roll225.json");
  const TextureExperiment e = prepare_texture_experiment(scene, 1);
  for (const TextureChoice& choice : parse_texture_choices("all")) {
    const TextureResult one = run_texture_choice(scene, e, choice, 1, Derivatives::analytic, 1);
    const TextureResult two = run_texture_choice(scene, e, choice, 1, Derivatives::analytic, 2);
    EXPECT_EQ(one.frame.color, two.frame.color) << choice.label;
    EXPECT_EQ(one.frame.fetches, two.frame.fetches) << choice.label;
    EXPECT_EQ(one.frame.lod, two.frame.lod) << choice.label;
    for (const char* counter : {"texture/samples", "texture/texel_fetches", "texture/probes"}) {
      EXPECT_EQ(one.frame.counters.get(counter), two.frame.counters.get(counter))
          << choice.label << " " << counter;
    }
  }
}

}  // namespace
}  // namespace cgw

namespace cgw {
namespace {

// The checker's texels are 0.5 + 0.5 s(i) s(j) with s = +-1 per square, and bilinear
// reconstruction is separable and linear, so the reconstructed image is 0.5 + 0.5 S(x) S(y) with
// S the piecewise-linear interpolation of s between texel centres. Its integral over a pixel's
// axis-aligned footprint is a product of two exact 1D integrals: a closed-form truth.
double integral_of_s(double a, double b, int texels_per_square, int size) {
  const auto s = [&](int k) {
    const int wrapped = ((k % size) + size) % size;
    return (wrapped / texels_per_square) % 2 == 0 ? 1.0 : -1.0;
  };
  double sum = 0;
  for (int k = static_cast<int>(std::floor(a - 0.5)); k + 0.5 < b; ++k) {
    const double lo = std::max(a, k + 0.5), hi = std::min(b, k + 1.5);
    if (hi <= lo) continue;
    const auto at = [&](double x) { return s(k) + (s(k + 1) - s(k)) * (x - (k + 0.5)); };
    sum += (hi - lo) * (at(lo) + at(hi)) / 2;  // trapezoid: exact for a linear piece
  }
  return sum;
}

TEST(TextureTruth, SupersamplingConvergesToTheClosedFormFilteredChecker) {
  constexpr int kSize = 64, kCells = 16, kSquare = kSize / kCells, kPixels = 24;
  constexpr double kRatio = 3.7, kOffset = 1.3;  // texels per pixel, texel offset of pixel 0
  Scene scene = test::pixel_scene(kPixels, kPixels);
  test::add_checker_window(scene, kPixels, kSize, kCells, kRatio, kOffset);
  double worst16 = 0, worst64 = 0;
  for (int n : {16, 64}) {
    const TextureExperiment e = run_texture_experiment(scene, {}, n, 1);
    for (int j = 0; j < kPixels; ++j) {
      for (int i = 0; i < kPixels; ++i) {
        const double iu =
            integral_of_s(kOffset + i * kRatio, kOffset + (i + 1) * kRatio, kSquare, kSize);
        const double iv =
            integral_of_s(kOffset + j * kRatio, kOffset + (j + 1) * kRatio, kSquare, kSize);
        const double exact = 0.5 + 0.5 * iu * iv / (kRatio * kRatio);
        const double got = e.supersampled.color[e.supersampled.index(i, j)].g;
        (n == 16 ? worst16 : worst64) =
            std::max(n == 16 ? worst16 : worst64, std::abs(got - exact));
      }
    }
  }
  EXPECT_LT(worst16, 0.01);
  EXPECT_LT(worst64, 0.003);
  EXPECT_LT(worst64, worst16);
}

}  // namespace
}  // namespace cgw

namespace cgw {
namespace {

TEST(TextureFilters, EwaBoundsItsWorkWhenMaxLodHoldsAHugeFootprintOnTheBase) {
  const Texture t = checker(1024, 16);
  const auto ewa = make("ewa", t, {{"max-lod", "0"}});
  SampleCounters c;
  // 300 texels by 300 texels on level 0 would be ~70,000 texels; the limit moves it coarser.
  const glm::vec4 v = ewa->sample({{0.5, 0.5}, {300.0 / 1024, 0.0}, {0.0, 300.0 / 1024}}, c);
  EXPECT_LE(c.fetches.texels, 65536u);
  EXPECT_NEAR(v.r, 0.5f, 0.05f);
}

}  // namespace
}  // namespace cgw
