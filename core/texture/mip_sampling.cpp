#include "texture/mip_sampling.h"

#include <algorithm>
#include <array>

#include "common/vector_clones.h"

namespace cgw {

namespace {
// Always inlined, so that each clone of sample_mip_run gets its own copy.
template <bool kRepeatPow2>
[[gnu::always_inline]] inline void mip_run(const std::vector<TextureLevel>& levels, const TextureSampling& sampling,
                                           const MipSamplingSetup& setup, std::span<const Footprint> footprints,
                                           std::span<glm::vec4> out, std::span<SampleCounters> counters) {
  constexpr std::size_t kBatch = 32;
  std::array<MipLookup, kBatch> lookups;
  const int level_count = static_cast<int>(levels.size());
  for (std::size_t b = 0; b < footprints.size(); b += kBatch) {
    const std::size_t n = std::min(kBatch, footprints.size() - b);
    for (std::size_t k = 0; k < n; ++k) {
      lookups[k] = counted_mip_lookup(level_count, setup.lambda(footprints[b + k]), setup.mode, setup.mag_switch,
                                      counters[b + k]);
    }
    for (std::size_t k = 0; k < n; ++k) {
      out[b + k] = sample_mip_lookup<kRepeatPow2>(levels, sampling, footprints[b + k].uv, lookups[k],
                                                  counters[b + k].fetches);
    }
  }
}
}  // namespace

bool all_repeat_power_of_two(const std::vector<TextureLevel>& levels, const TextureSampling& sampling) {
  for (const TextureLevel& l : levels) {
    if (!repeats_power_of_two(l, sampling)) return false;
  }
  return !levels.empty();
}

CGW_VECTOR_CLONES void sample_mip_run(const std::vector<TextureLevel>& levels, const TextureSampling& sampling,
                                      const MipSamplingSetup& setup, std::span<const Footprint> footprints,
                                      std::span<glm::vec4> out, std::span<SampleCounters> counters) noexcept {
  if (setup.repeat_pow2) {
    mip_run<true>(levels, sampling, setup, footprints, out, counters);
  } else {
    mip_run<false>(levels, sampling, setup, footprints, out, counters);
  }
}

std::vector<OptionSpec> mip_build_option_specs() {
  return {{"mip-kernel", "downsampling kernel that builds the levels", "box", {"box", "gauss", "lanczos"}},
          {"gamma", "correct: filter in linear light; ignore: filter sRGB codes (wrong, for comparison)",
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
