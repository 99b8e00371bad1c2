#include "texture/mip_sampling.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstring>

#include "common/vector_clones.h"
#include "texture/texel_lanes.h"

namespace cgw {

namespace {
// The samples from `first` on, one at a time. Always inlined, so that each clone of
// sample_mip_run gets its own copy.
template <bool kRepeatPow2>
[[gnu::always_inline]] inline void mip_run(const std::vector<TextureLevel>& levels,
                                           const TextureSampling& sampling,
                                           const MipSamplingSetup& setup,
                                           const FootprintRun& footprints, RunResults& out,
                                           std::size_t first) {
  constexpr std::size_t kBatch = 32;
  std::array<MipLookup, kBatch> lookups;
  std::array<SampleCounters, kBatch> counters;
  const int level_count = static_cast<int>(levels.size());
  for (std::size_t b = first; b < footprints.size(); b += kBatch) {
    const std::size_t n = std::min(kBatch, footprints.size() - b);
    for (std::size_t k = 0; k < n; ++k) {
      counters[k] = {};
      lookups[k] = counted_mip_lookup(level_count, setup.lambda(footprints[b + k]), setup.mode,
                                      setup.mag_switch, counters[k]);
    }
    for (std::size_t k = 0; k < n; ++k) {
      const glm::dvec2 uv(footprints.u[b + k], footprints.v[b + k]);
      const glm::vec4 texel =
          sample_mip_lookup<kRepeatPow2>(levels, sampling, uv, lookups[k], counters[k].fetches);
      out.record(b + k, texel, counters[k]);
    }
  }
}
// Sample i's lookup as the scalar code takes it, for lanes out of the vector path's range (huge
// or NaN texel coordinates): rare, so out of line, not copied into every lane of the lane loop.
[[gnu::noinline]] void lookup_one_by_one(const std::vector<TextureLevel>& levels,
                                         const TextureSampling& sampling,
                                         const FootprintRun& footprints, std::size_t i,
                                         const MipLookup& lookup, RunResults& out) noexcept {
  FetchCount fetches;
  const glm::dvec2 uv(footprints.u[i], footprints.v[i]);
  out.texels[i] = sample_mip_lookup<true>(levels, sampling, uv, lookup, fetches);
  out.fetches[i] = static_cast<std::uint32_t>(fetches.texels);
}

// The lane loops, four lanes for the clones below and eight for AVX-512 (compiled for it).
namespace mip_lanes_four {
namespace lanes = texel_lanes;
#include "texture/mip_run_lanes.inc"
}  // namespace mip_lanes_four
#if CGW_HAS_WIDE_LANES
CGW_BEGIN_WIDE_LANES
namespace mip_lanes_eight {
namespace lanes = texel_lanes_wide;
#include "texture/mip_run_lanes.inc"
}  // namespace mip_lanes_eight
CGW_END_WIDE_LANES
#endif

// Four lanes, compiled for AVX2 and the baseline; every other case of sample_mip_run too.
CGW_VECTOR_CLONES void sample_mip_run_four(const std::vector<TextureLevel>& levels,
                                           const TextureSampling& sampling,
                                           const MipSamplingSetup& setup,
                                           const FootprintRun& footprints,
                                           RunResults& out) noexcept {
  if (setup.repeat_pow2 && !setup.piecewise_linear_log2) {
    mip_lanes_four::sample_mip_run_lanes<4>(levels, sampling, setup, footprints, out);
  } else if (setup.repeat_pow2) {
    mip_run<true>(levels, sampling, setup, footprints, out, 0);
  } else {
    mip_run<false>(levels, sampling, setup, footprints, out, 0);
  }
}

#if CGW_HAS_WIDE_LANES
CGW_BEGIN_WIDE_LANES
// Eight lanes for AVX-512, whose 64-byte vectors hold eight doubles: the set-up of eight samples
// in one instruction where AVX2 takes two.
void sample_mip_run_eight(const std::vector<TextureLevel>& levels, const TextureSampling& sampling,
                          const MipSamplingSetup& setup, const FootprintRun& footprints,
                          RunResults& out) noexcept {
  mip_lanes_eight::sample_mip_run_lanes<8>(levels, sampling, setup, footprints, out);
}
CGW_END_WIDE_LANES
#endif

CGW_VECTOR_CLONES std::size_t level_run_four(const TextureLevel& level, bool nearest,
                                             const FootprintRun& footprints,
                                             RunResults& out) noexcept {
  return mip_lanes_four::level_run_lanes<4>(level, nearest, footprints, out);
}
#if CGW_HAS_WIDE_LANES
CGW_BEGIN_WIDE_LANES
std::size_t level_run_eight(const TextureLevel& level, bool nearest, const FootprintRun& footprints,
                            RunResults& out) noexcept {
  return mip_lanes_eight::level_run_lanes<8>(level, nearest, footprints, out);
}
CGW_END_WIDE_LANES
#endif

}  // namespace

std::size_t sample_level_run_lanes(const TextureLevel& level, bool nearest,
                                   const FootprintRun& footprints, RunResults& out) noexcept {
#if CGW_HAS_WIDE_LANES
  if (wide_lanes_enabled()) return level_run_eight(level, nearest, footprints, out);
#endif
  return level_run_four(level, nearest, footprints, out);
}

bool all_repeat_power_of_two(const std::vector<TextureLevel>& levels,
                             const TextureSampling& sampling) {
  for (const TextureLevel& l : levels) {
    if (!repeats_power_of_two(l, sampling)) return false;
  }
  return !levels.empty();
}

void sample_mip_run(const std::vector<TextureLevel>& levels, const TextureSampling& sampling,
                    const MipSamplingSetup& setup, const FootprintRun& footprints,
                    RunResults& out) noexcept {
#if CGW_HAS_WIDE_LANES
  if (setup.repeat_pow2 && !setup.piecewise_linear_log2 && wide_lanes_enabled()) {
    return sample_mip_run_eight(levels, sampling, setup, footprints, out);
  }
#endif
  sample_mip_run_four(levels, sampling, setup, footprints, out);
}

std::vector<OptionSpec> mip_build_option_specs() {
  return {{"mip-kernel",
           "downsampling kernel that builds the levels",
           "box",
           {"box", "gauss", "lanczos"}},
          {"gamma",
           "correct: filter in linear light; ignore: filter sRGB codes (wrong, for comparison)",
           "correct",
           {"correct", "ignore"}}};
}

std::vector<OptionSpec> mip_filter_option_specs(std::vector<OptionSpec> extra) {
  std::vector<OptionSpec> options = mip_build_option_specs();
  for (OptionSpec& s : lod_option_specs()) options.push_back(std::move(s));
  for (OptionSpec& s : extra) options.push_back(std::move(s));
  return options;
}

MipBuildOptions parse_mip_build_options(const OptionValues& values) {
  MipBuildOptions o;
  o.kernel = mip_kernel_from_string(values.at("mip-kernel")).value_or(MipKernel::box);
  const auto gamma = values.find("gamma");  // filters without the option filter in linear light
  o.gamma_correct = gamma == values.end() || gamma->second == "correct";
  return o;
}

}  // namespace cgw
