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
[[gnu::always_inline]] inline void mip_run(const std::vector<TextureLevel>& levels, const TextureSampling& sampling,
                                           const MipSamplingSetup& setup, const FootprintRun& footprints,
                                           RunResults& out, std::size_t first) {
  constexpr std::size_t kBatch = 32;
  std::array<MipLookup, kBatch> lookups;
  std::array<SampleCounters, kBatch> counters;
  const int level_count = static_cast<int>(levels.size());
  for (std::size_t b = first; b < footprints.size(); b += kBatch) {
    const std::size_t n = std::min(kBatch, footprints.size() - b);
    for (std::size_t k = 0; k < n; ++k) {
      counters[k] = {};
      lookups[k] = counted_mip_lookup(level_count, setup.lambda(footprints[b + k]), setup.mode, setup.mag_switch,
                                      counters[k]);
    }
    for (std::size_t k = 0; k < n; ++k) {
      const glm::dvec2 uv(footprints.u[b + k], footprints.v[b + k]);
      const glm::vec4 texel = sample_mip_lookup<kRepeatPow2>(levels, sampling, uv, lookups[k], counters[k].fetches);
      out.record(b + k, texel, counters[k]);
    }
  }
}
// counted_mip_lookup() for four samples as lanes: lambda[0..3] in, look[0..3] and their LODs
// lod_out[0..3] out, the same numbers (level indices and weights) as the scalar choice for every
// lambda that clamp_lod can give (finite, or infinite from a zero footprint).
template <MipMode kMode>
[[gnu::always_inline]] inline void counted_mip_lookups(const double* lambda, int last, double magnify_below,
                                                       MipLookup* look, float* lod_out) {
  using texel_lanes::F32;
  using texel_lanes::F64;
  using texel_lanes::I32;
  using texel_lanes::I64;
  constexpr bool kNearestTexel = kMode == MipMode::nearest_mip_nearest || kMode == MipMode::nearest_mip_linear;
  constexpr bool kLinearMip = kMode == MipMode::nearest_mip_linear || kMode == MipMode::trilinear;
  F64 lam;
  std::memcpy(&lam, lambda, sizeof lam);
  const F64 zero = F64{} + 0.0, last_level = zero + static_cast<double>(last);
  F64 level0, level1, weight = zero;
  if constexpr (kLinearMip) {  // linear_levels
    F64 floor_lambda;
    for (int k = 0; k < 4; ++k) floor_lambda[k] = std::floor(lam[k]);
    const I64 inside = (lam > 0.0) & (lam < last_level);
    level0 = inside ? floor_lambda : (lam >= last_level ? last_level : zero);
    level1 = inside ? floor_lambda + 1.0 : level0;
    weight = inside ? lam - floor_lambda : zero;
  } else {  // nearest_level: ceil(lambda + 1/2) - 1, at most the last level
    F64 up;
    for (int k = 0; k < 4; ++k) up[k] = std::ceil(lam[k] + 0.5) - 1.0;
    level0 = lam > 0.5 ? (up < last_level ? up : last_level) : zero;
    level1 = level0;
  }
  const I64 magnify = lam <= magnify_below;  // mip_lookup's c: bilinear on level 0
  level0 = magnify ? zero : level0, level1 = magnify ? zero : level1, weight = magnify ? zero : weight;
  const I32 l0 = __builtin_convertvector(level0, I32), l1 = __builtin_convertvector(level1, I32);
  const F32 w = __builtin_convertvector(weight, F32), lod = __builtin_convertvector(lam, F32);
  for (int m = 0; m < 4; ++m) look[m] = {kNearestTexel && magnify[m] == 0, {l0[m], l1[m], w[m]}};
  std::memcpy(lod_out, &lod, sizeof lod);
}

// The repeat / power-of-two case with the exact log2, four samples at a time, in batches: every
// LOD of the batch first (independent chains that overlap), then per four samples the level
// choice (counted_mip_lookups), then per four samples the taps of the level(s), then the texel
// reads and sums per sample. The same numbers as mip_run<true> (texel_lanes.h).
template <MipMode kMode>
[[gnu::always_inline]] inline void mip_run_lanes(const std::vector<TextureLevel>& levels,
                                                 const TextureSampling& sampling, const MipSamplingSetup& setup,
                                                 const FootprintRun& footprints, RunResults& out) {
  using texel_lanes::F64;
  using texel_lanes::I32;
  // The mode as a constant folds away what it never does: a nearest texel in the linear-texel
  // modes (only magnification is bilinear in the nearest ones), a second level in the nearest-mip ones.
  constexpr bool kNearestTexel = kMode == MipMode::nearest_mip_nearest || kMode == MipMode::nearest_mip_linear;
  constexpr bool kLinearMip = kMode == MipMode::nearest_mip_linear || kMode == MipMode::trilinear;
  constexpr std::size_t kBatch = 32;  // a multiple of 4
  std::array<double, kBatch> lambda;
  std::array<MipLookup, kBatch> look;
  const int level_count = static_cast<int>(levels.size());
  const double magnify_below = kNearestTexel && setup.mag_switch == MagSwitch::spec ? 0.5 : 0.0;  // mip_lookup's c
  const std::size_t whole = footprints.size() / 4 * 4;
  for (std::size_t b = 0; b < whole; b += kBatch) {
    const std::size_t n = std::min(kBatch, whole - b);
    for (std::size_t k = 0; k < n; k += 4) {
      texel_lanes::clamped_lods(footprints, b + k, setup.base_width, setup.base_height, setup.lod, lambda.data() + k);
    }
    for (std::size_t k = 0; k < n; k += 4) {
      counted_mip_lookups<kMode>(lambda.data() + k, level_count - 1, magnify_below, look.data() + k,
                                 out.lod.data() + b + k);
    }
    out.probes += n;
    for (std::size_t k = 0; k < n; k += 4) {
      const MipLookup* l = look.data() + k;
      const auto level = [&](int m, int slot) __attribute__((always_inline)) -> const TextureLevel& {
        const LevelChoice& c = l[m].levels;
        return levels[std::size_t(slot == 0 ? c.level0 : c.level1)];
      };
      F64 u, v;
      texel_lanes::uv_lanes(footprints, b + k, u, v);
      const auto nearest = [&](int m) __attribute__((always_inline)) {
        return kNearestTexel && l[m].nearest_texel;
      };
      const F64 shift = {nearest(0) ? 0.0 : 0.5, nearest(1) ? 0.0 : 0.5, nearest(2) ? 0.0 : 0.5, nearest(3) ? 0.0 : 0.5};
      // The sides of each lane's level in `slot`: broadcast when the four lanes share it (along
      // a row they mostly do), else gathered lane by lane.
      const auto sides = [&](int slot, I32& w, I32& h) __attribute__((always_inline)) {
        const auto index = [&](int m) __attribute__((always_inline)) {
          return slot == 0 ? l[m].levels.level0 : l[m].levels.level1;
        };
        if (index(0) == index(1) && index(0) == index(2) && index(0) == index(3)) {
          w = I32{} + level(0, slot).width, h = I32{} + level(0, slot).height;
        } else {
          w = I32{level(0, slot).width, level(1, slot).width, level(2, slot).width, level(3, slot).width};
          h = I32{level(0, slot).height, level(1, slot).height, level(2, slot).height, level(3, slot).height};
        }
      };
      I32 w0, h0;
      sides(0, w0, h0);
      const auto blends = [&](int m) __attribute__((always_inline)) {
        return kLinearMip && blends_levels(l[m].levels);
      };
      const bool any_blend = blends(0) || blends(1) || blends(2) || blends(3);  // never in the nearest-mip modes
      texel_lanes::Taps t0, t1;
      const auto second_taps = [&]() __attribute__((always_inline)) {
        I32 w1, h1;
        sides(1, w1, h1);
        return texel_lanes::repeat_pow2_taps(u, v, w1, h1, shift, t1);
      };
      const bool in_range = texel_lanes::repeat_pow2_taps(u, v, w0, h0, shift, t0) && (!any_blend || second_taps());
      for (int m = 0; m < 4; ++m) {
        const std::size_t i = b + k + std::size_t(m);
        if (!in_range) {
          FetchCount fetches;
          const glm::dvec2 uv(footprints.u[i], footprints.v[i]);
          out.texels[i] = sample_mip_lookup<true>(levels, sampling, uv, l[m], fetches);
          out.fetches[i] = static_cast<std::uint32_t>(fetches.texels);
          continue;
        }
        const auto read = [&](int slot, const texel_lanes::Taps& t) __attribute__((always_inline)) {
          const glm::vec4* texels = level(m, slot).texels.data();
          return nearest(m) ? texels[t.o00[m]] : texel_lanes::vec4_of(texel_lanes::bilinear(texels, t, m));
        };
        const std::uint32_t taps = nearest(m) ? 1 : 4;
        const glm::vec4 r = read(0, t0);
        out.texels[i] = blends(m) ? blend_levels(l[m].levels, r, read(1, t1)) : r;
        out.fetches[i] = blends(m) ? 2 * taps : taps;
      }
    }
  }
  mip_run<true>(levels, sampling, setup, footprints, out, whole);  // the last samples, fewer than 4
}

}  // namespace

bool all_repeat_power_of_two(const std::vector<TextureLevel>& levels, const TextureSampling& sampling) {
  for (const TextureLevel& l : levels) {
    if (!repeats_power_of_two(l, sampling)) return false;
  }
  return !levels.empty();
}

CGW_VECTOR_CLONES void sample_mip_run(const std::vector<TextureLevel>& levels, const TextureSampling& sampling,
                                      const MipSamplingSetup& setup, const FootprintRun& footprints,
                                      RunResults& out) noexcept {
  if (setup.repeat_pow2 && !setup.piecewise_linear_log2) {
    switch (setup.mode) {
      case MipMode::nearest_mip_nearest:
        return mip_run_lanes<MipMode::nearest_mip_nearest>(levels, sampling, setup, footprints, out);
      case MipMode::linear_mip_nearest:
        return mip_run_lanes<MipMode::linear_mip_nearest>(levels, sampling, setup, footprints, out);
      case MipMode::nearest_mip_linear:
        return mip_run_lanes<MipMode::nearest_mip_linear>(levels, sampling, setup, footprints, out);
      case MipMode::trilinear:
        return mip_run_lanes<MipMode::trilinear>(levels, sampling, setup, footprints, out);
    }
  } else if (setup.repeat_pow2) {
    mip_run<true>(levels, sampling, setup, footprints, out, 0);
  } else {
    mip_run<false>(levels, sampling, setup, footprints, out, 0);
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
