// A filter's sample_run (the loop the frames use, vectorised eight or four samples at a time in
// the mip modes) must be its sample() to the bit, with the same counts (the probes summed), on any
// footprint: ordinary ones, magnification, whole-number texel coordinates and levels of detail
// (where floor steps), huge coordinates (beyond the vector path's range), zero, subnormal and
// NaN derivatives; on power-of-two repeat textures (the vector path) and on others.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdint>
#include <cstring>
#include <limits>
#include <string>
#include <vector>

#include "common/vector_clones.h"
#include "texture/lod_log2.h"
#include "texture/mip_sampling.h"
#include "texture/registry.h"
#include "texture/texture_source.h"
#include "texture/textured_pixels.h"

namespace cgw {
namespace {

struct Random {
  std::uint64_t state = 0x9e3779b97f4a7c15ULL;
  double uniform(double lo, double hi) {  // xorshift64
    state ^= state << 13, state ^= state >> 7, state ^= state << 17;
    return lo + (hi - lo) * static_cast<double>(state >> 11) * 0x1p-53;
  }
};

std::vector<Footprint> varied_footprints(std::size_t n) {
  Random r;
  std::vector<Footprint> out;
  for (std::size_t k = 0; k < n; ++k) {
    Footprint f;
    f.uv = {r.uniform(-50, 50), r.uniform(-50, 50)};
    const double scale = std::pow(10.0, r.uniform(-6, 1)), angle = r.uniform(0, 6.3),
                 stretch = r.uniform(1, 30);
    f.duv_dx = scale * glm::dvec2(std::cos(angle), std::sin(angle)) * stretch;
    f.duv_dy = scale * glm::dvec2(-std::sin(angle), std::cos(angle));
    switch (k % 37) {
      case 3:
        f.duv_dx = f.duv_dy = {0, 0};
        break;  // lambda = -infinity: magnification
      case 7:
        f.uv = {3e9, -2e12};
        break;  // beyond 2^30 texels
      case 11:
        f.duv_dx = {1e-160, 0}, f.duv_dy = {0, 0};
        break;  // rho^2 subnormal
      case 13:
        f.duv_dx = {std::nan(""), 0};
        break;
      case 17:
        f.uv = {std::nan(""), 0.25};
        break;
      case 19:
        f.duv_dx = {1e200, 0};
        break;  // rho^2 overflows to infinity
      case 23:  // dyadic coordinates: texel coordinates that are whole numbers, where floor steps
        f.uv = {std::ldexp(double(k % 97), -5), std::ldexp(double(k % 89), -6)};
        break;
      case 29:  // lambda a whole number on a 64-texel-wide texture: a level boundary, weight 0
        f.duv_dx = {std::ldexp(1.0, int(k % 5)) / 64.0, 0}, f.duv_dy = {0, 0};
        break;
      case 31:  // both
        f.uv = {std::ldexp(double(k % 97), -6), std::ldexp(double(k % 89), -5)};
        f.duv_dx = {std::ldexp(1.0, int(k % 6)) / 64.0, 0}, f.duv_dy = {0, 0};
        break;
      default:
        break;
    }
    out.push_back(f);
  }
  return out;
}

Texture checker(int w, int h, WrapMode wrap) {
  TextureDesc d;
  d.procedural = ProceduralKind::checker;
  d.width = w, d.height = h, d.cells = 4;
  d.sampling.wrap_s = d.sampling.wrap_t = wrap;
  return make_texture(d, "test");
}

void expect_run_is_sample(const Texture& tex, const std::string& filter,
                          const OptionValues& given) {
  const TextureFilterInfo& info = TextureFilterRegistry::instance().get(filter);
  const auto f = info.create(resolve_options(info.name, info.options, given), tex);
  const std::vector<Footprint> footprints = varied_footprints(1003);  // not a multiple of 4
  // Filled with what no sample gives, so that an entry the run leaves unwritten shows.
  std::vector<glm::vec4> texels(footprints.size(), glm::vec4(-7.0f));
  std::vector<std::uint32_t> fetches(footprints.size(), 777777);
  std::vector<float> lods(footprints.size(), -7.0f);
  RunResults out{texels, fetches, lods};
  f->sample_run(FootprintBuffer(footprints).run(footprints.size()), out);
  std::uint64_t probes = 0;
  for (std::size_t k = 0; k < footprints.size(); ++k) {
    SampleCounters c;
    const glm::vec4 one = f->sample(footprints[k], c);
    ASSERT_EQ(std::memcmp(&one, &texels[k], sizeof one), 0)
        << filter << " sample " << k << ": " << one.r << " against " << texels[k].r;
    ASSERT_EQ(c.fetches.texels, fetches[k]) << filter << " sample " << k;
    ASSERT_EQ(std::memcmp(&c.lod, &lods[k], sizeof c.lod), 0) << filter << " sample " << k;
    probes += c.probes;
  }
  EXPECT_EQ(out.probes, probes) << filter;
}

// Eight lanes where the CPU has AVX-512 (vector_lanes() says which ran), then four.
TEST(TextureRuns, EveryFilterSamplesARunToTheBitAsItSamplesEachFootprint) {
  const Texture pow2 = checker(64, 32, WrapMode::repeat);
  const Texture npot = checker(48, 20, WrapMode::repeat);
  const Texture clamped = checker(64, 32, WrapMode::clamp_to_edge);
  for (const bool wide : {true, false}) {
    const WideLanesAllowed chosen(wide);
    SCOPED_TRACE("mip lanes " + std::to_string(vector_lanes()));
    for (const TextureFilterInfo& info : TextureFilterRegistry::instance().all()) {
      for (const Texture* tex : {&pow2, &npot, &clamped}) expect_run_is_sample(*tex, info.name, {});
    }
    for (const char* mode :
         {"nearest-mip-nearest", "linear-mip-nearest", "nearest-mip-linear", "trilinear"}) {
      expect_run_is_sample(pow2, mode,
                           {{"lod-bias", "1.5"}, {"min-lod", "0.75"}, {"max-lod", "3.25"}});
      expect_run_is_sample(pow2, mode, {{"mag-switch", "zero"}});
      expect_run_is_sample(pow2, mode, {{"lod-log2", "llvmpipe"}});
    }
  }
}

TEST(TextureRuns, FourLanesAreTakenWhenAskedAndEightOnlyWhereTheCpuHasThem) {
  {
    const WideLanesAllowed four(false);
    EXPECT_EQ(vector_lanes(), 4);
  }
  EXPECT_EQ(vector_lanes(), cpu_has_wide_lanes() ? 8 : 4);
}

TEST(TextureRuns, ARunEndsAtTheFirstOtherIdFromAnyStartAndLength) {
  // Runs of 1 to 9 pixels (shorter and longer than the four compared at once) and of 15 to 17,
  // 31 and 33 (around the sixteen compared at once), ids differing in one byte only.
  std::vector<PolygonId> ids;
  PolygonId next = 0x01010100u;
  for (PolygonId run : {1u, 2u, 3u, 4u, 5u, 6u, 7u, 8u, 9u, 15u, 16u, 17u, 31u, 33u}) {
    ids.insert(ids.end(), run, next);
    next ^= 1u;  // each run's id differs from its neighbours'
  }
  const int width = static_cast<int>(ids.size());
  for (int end = 0; end <= width; ++end) {
    for (int i = 0; i < end; ++i) {
      int expected = i;
      while (expected < end && ids[std::size_t(expected)] == ids[std::size_t(i)]) ++expected;
      ASSERT_EQ(run_end(ids.data(), i, end, ids[std::size_t(i)]), expected)
          << "from " << i << " to " << end;
    }
  }
}

TEST(TextureLod, Log2IsWithinFourUnitsInTheLastPlaceAndExactAtPowersOfTwo) {
  Random r;
  for (int k = 0; k < 200000; ++k) {
    const double x = std::exp2(r.uniform(-1070, 1020));
    const double exact = std::log2(x);
    EXPECT_NEAR(lod_log2(x), exact,
                4 * std::numeric_limits<double>::epsilon() * std::max(1.0, std::fabs(exact)))
        << x;
  }
  for (int e = -1074; e <= 1023; ++e) ASSERT_EQ(lod_log2(std::ldexp(1.0, e)), e);
  EXPECT_EQ(lod_log2(0.0), -std::numeric_limits<double>::infinity());
  EXPECT_EQ(lod_log2(-2.0), -std::numeric_limits<double>::infinity());
  EXPECT_EQ(lod_log2(std::numeric_limits<double>::infinity()),
            std::numeric_limits<double>::infinity());
  EXPECT_TRUE(std::isnan(lod_log2(std::nan(""))));
}

}  // namespace
}  // namespace cgw
