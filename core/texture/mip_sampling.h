// Sampling a mip-map at a given level of detail, OpenGL 4.6 section 8.14-8.14.3:
//   1. lambda <= c: magnification, bilinear on level 0 (the magnification filter is LINEAR,
//      OpenGL's default; c = 1/2 for the NEAREST_MIPMAP_* minification filters, else 0),
//   2. otherwise the minification filter: texel filter (nearest or bilinear) in the level(s)
//      chosen by mip filter (nearest level, or the two levels around lambda blended).
// Shared by the four mip modes, the anisotropic probes and the option parsing of every filter
// that builds levels.
#pragma once

#include <optional>
#include <span>
#include <string>
#include <string_view>
#include <vector>

#include "common/options.h"
#include "texture/mip_pyramid.h"
#include "texture/texture_filter.h"

namespace cgw {

enum class MipMode { nearest_mip_nearest, linear_mip_nearest, nearest_mip_linear, trilinear };
// spec: c as above; zero: c = 0 for every mode, as Mesa's llvmpipe does (to compare with it).
enum class MagSwitch { spec, zero };

// sample_mip (below) in its two steps, for filters that probe one level of detail at several points
// (aniso): the levels and texel filter for lambda, decided once, then a lookup at each point.
// Counters are the caller's (sample_mip adds one probe and sets the LOD).
struct MipLookup {
  bool nearest_texel = false;  // nearest, else bilinear, in the chosen level(s)
  LevelChoice levels;          // level1 blended in when weight1 > 0
};
// Inline, with the lookup below: the inner loop of every mip filter.
inline MipLookup mip_lookup(int level_count, double lambda, MipMode mode,
                            MagSwitch mag_switch = MagSwitch::spec) {
  const bool nearest_texel =
      mode == MipMode::nearest_mip_nearest || mode == MipMode::nearest_mip_linear;
  const bool linear_mip = mode == MipMode::nearest_mip_linear || mode == MipMode::trilinear;
  const double c = nearest_texel && mag_switch == MagSwitch::spec ? 0.5 : 0.0;
  if (lambda <= c) return {false, {0, 0, 0.0f}};  // magnification: bilinear on level 0
  const int last = level_count - 1;
  return {nearest_texel, linear_mip ? linear_levels(lambda, last) : nearest_level(lambda, last)};
}

// The texel of one of a lookup's levels, nearest or bilinear as the lookup says.
// kRepeatPow2: the caller checked repeats_power_of_two() for every level (texel_sampling.h).
template <bool kRepeatPow2 = false>
inline glm::vec4 sample_mip_level(const std::vector<TextureLevel>& levels,
                                  const TextureSampling& sampling, glm::dvec2 uv,
                                  const MipLookup& lookup, int level, FetchCount& fetches) {
  const TextureLevel& l = levels[static_cast<std::size_t>(level)];
  if constexpr (kRepeatPow2) {
    return lookup.nearest_texel ? sample_nearest_repeat_pow2(l, uv, fetches)
                                : sample_bilinear_repeat_pow2(l, uv, fetches);
  }
  return lookup.nearest_texel ? sample_nearest(l, sampling, uv, fetches)
                              : sample_bilinear(l, sampling, uv, fetches);
}
// Whether a lookup blends in its second level.
inline bool blends_levels(const LevelChoice& choice) {
  return choice.level1 != choice.level0 && choice.weight1 != 0.0f;
}
// Two levels' texels (or sums of texels) blended by the choice's weight.
inline glm::vec4 blend_levels(const LevelChoice& choice, const glm::vec4& t0, const glm::vec4& t1) {
  return (1.0f - choice.weight1) * t0 + choice.weight1 * t1;
}

template <bool kRepeatPow2 = false>
inline glm::vec4 sample_mip_lookup(const std::vector<TextureLevel>& levels,
                                   const TextureSampling& sampling, glm::dvec2 uv,
                                   const MipLookup& lookup, FetchCount& fetches) {
  const LevelChoice& choice = lookup.levels;
  const glm::vec4 t0 =
      sample_mip_level<kRepeatPow2>(levels, sampling, uv, lookup, choice.level0, fetches);
  if (!blends_levels(choice)) return t0;
  return blend_levels(
      choice, t0,
      sample_mip_level<kRepeatPow2>(levels, sampling, uv, lookup, choice.level1, fetches));
}

// mip_lookup for one probe of one sample, counted: the LOD it used and one probe more.
inline MipLookup counted_mip_lookup(int level_count, double lambda, MipMode mode,
                                    MagSwitch mag_switch, SampleCounters& counters) {
  counters.lod = static_cast<float>(lambda);
  ++counters.probes;
  return mip_lookup(level_count, lambda, mode, mag_switch);
}

inline glm::vec4 sample_mip(const std::vector<TextureLevel>& levels,
                            const TextureSampling& sampling, glm::dvec2 uv, double lambda,
                            MipMode mode, SampleCounters& counters,
                            MagSwitch mag_switch = MagSwitch::spec) {
  const MipLookup lookup =
      counted_mip_lookup(static_cast<int>(levels.size()), lambda, mode, mag_switch, counters);
  return sample_mip_lookup(levels, sampling, uv, lookup, counters.fetches);
}

// How a mip filter turns a footprint into a lookup: its mode, its LOD options and which log2.
struct MipSamplingSetup {
  MipMode mode = MipMode::trilinear;
  MagSwitch mag_switch = MagSwitch::spec;
  LodOptions lod;
  bool piecewise_linear_log2 = false;  // llvmpipe's approximation (footprint.h), else exact
  int base_width = 1, base_height = 1;
  bool repeat_pow2 = false;  // every level repeats_power_of_two(): the bilinear fast path
  double lambda(const Footprint& f) const {
    return clamp_lod(piecewise_linear_log2 ? piecewise_linear_lod(f, base_width, base_height)
                                           : unclamped_lod(f, base_width, base_height),
                     lod);
  }
};
// sample_mip() for each footprint of a run (TextureFilter::sample_run), compiled per instruction
// set (common/vector_clones.h): in batches, every lambda and level choice first, then the texel
// reads, which no longer wait on their own log2 one by one.
// all_repeat_power_of_two(): whether MipSamplingSetup::repeat_pow2 may be set for these levels.
bool all_repeat_power_of_two(const std::vector<TextureLevel>& levels,
                             const TextureSampling& sampling);
// The repeat / power-of-two case with the exact log2 takes its samples eight at a time where the
// CPU has AVX-512, else four, with the same results; WideLanesAllowed(false)
// (common/vector_clones.h) makes it, and every other eight-lane path, take four anyway.
void sample_mip_run(const std::vector<TextureLevel>& levels, const TextureSampling& sampling,
                    const MipSamplingSetup& setup, const FootprintRun& footprints,
                    RunResults& out) noexcept;

// sample_level_run's vector loop for a level that repeats_power_of_two(): nearest (else
// bilinear) lookups eight or four at a time as above, from the run's first sample; returns how
// many it took (whole groups, up to the first one out of the vector path's range), with the
// scalar lookups' numbers.
std::size_t sample_level_run_lanes(const TextureLevel& level, bool nearest,
                                   const FootprintRun& footprints, RunResults& out) noexcept;

// --mip-kernel box|gauss|lanczos and --gamma correct|ignore, for every filter that builds levels.
std::vector<OptionSpec> mip_build_option_specs();
// mip_build_option_specs() and lod_option_specs(), then `extra`: the options of a filter that
// builds levels and picks them by LOD.
std::vector<OptionSpec> mip_filter_option_specs(std::vector<OptionSpec> extra = {});
MipBuildOptions parse_mip_build_options(const OptionValues& values);

}  // namespace cgw
