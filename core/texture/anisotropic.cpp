// aniso: footprint assembly as in EXT_texture_filter_anisotropic (course ch. 8, "unconstrained
// anisotropic filtering": cover the footprint with several squares instead of one):
//   1. the footprint's axes in base texels: P_x = |d(u w, v h)/dx|, P_y likewise,
//   2. N = min(ceil(P_max / P_min), max-aniso) probes; lambda = log2(P_max / N) + bias, clamped:
//      the minor axis picks the level,
//   3. N trilinear probes spaced evenly along the major axis (the line of anisotropy, any
//      orientation), centred on the sample point, averaged with equal weights (a box along
//      the line, like the pixel's own box). Every probe has the same two levels and weight, so
//      each level's bilinear texels are summed first and the two sums blended once.
#include <algorithm>
#include <array>
#include <cmath>

#include "common/vector_clones.h"
#include "texture/mip_sampling.h"
#include "texture/registry.h"
#include "texture/texel_lanes.h"

namespace cgw {
namespace {

constexpr std::int64_t kMaxAnisoLimit = 256;

class Anisotropic final : public TextureFilter {
 public:
  Anisotropic(const Texture& t, const MipBuildOptions& build, const LodOptions& lod, int max_aniso)
      : texture_(t), lod_(lod), max_aniso_(max_aniso), levels_(build_mip_levels(t, build)),
        repeat_pow2_(all_repeat_power_of_two(levels_, t.sampling)) {}

  glm::vec4 sample(const Footprint& f, SampleCounters& c) const override {
    return probe(f, setup(f, c), c);
  }
  void sample_run(const FootprintRun& footprints, RunResults& out) const override;
  std::size_t memory_bytes() const override { return total_bytes(levels_); }

 private:
  friend void anisotropic_run(const Anisotropic& filter, const FootprintRun& footprints,
                              RunResults& out) noexcept;
  static constexpr std::size_t kBatch = 32;
  struct Setup {
    int n = 1;             // probes
    glm::dvec2 major{0};   // the line of anisotropy, in uv
    MipLookup lookup;      // every probe has the same lambda: its levels are chosen once
  };
  // Steps 1 and 2.
  Setup setup(const Footprint& f, SampleCounters& c) const {
    const TexelAxes a = texel_axes(f, texture_.base().width, texture_.base().height);
    const double px = glm::length(a.x), py = glm::length(a.y);
    const double p_max = std::max(px, py), p_min = std::min(px, py);
    const int n = p_min > 0 ? std::clamp(static_cast<int>(std::ceil(p_max / p_min)), 1, max_aniso_)
                            : (p_max > 0 ? max_aniso_ : 1);
    const double lambda = clamp_lod(p_max > 0 ? std::log2(p_max / n) : lod_.min_lod, lod_);
    c.lod = static_cast<float>(lambda);
    c.probes += static_cast<std::uint64_t>(n);
    return {n, px >= py ? f.duv_dx : f.duv_dy,
            mip_lookup(static_cast<int>(levels_.size()), lambda, MipMode::trilinear)};
  }
  // Step 3, for any texture (probe_lanes below is the repeat / power-of-two case).
  glm::vec4 probe(const Footprint& f, const Setup& s, SampleCounters& c) const {
    glm::vec4 sum0(0.0f), sum1(0.0f);  // of level0's and level1's texels
    probe_sums<false>(f, s, 0, sum0, sum1, c);
    return average(s, sum0, sum1);
  }
  // Probes k0..n-1, one at a time, added to the two levels' sums. Always inlined, so that
  // anisotropic_run's clones get their own copy (common/vector_clones.h).
  template <bool kRepeatPow2>
  [[gnu::always_inline]] void probe_sums(const Footprint& f, const Setup& s, int k0, glm::vec4& sum0,
                                         glm::vec4& sum1, SampleCounters& c) const {
    const LevelChoice& choice = s.lookup.levels;
    const bool blend = blends_levels(choice);
    const double spacing = 1.0 / s.n;  // probe k at (k + 1/2) / n - 1/2 of the major axis
    for (int k = k0; k < s.n; ++k) {
      const glm::dvec2 uv = f.uv + s.major * ((k + 0.5) * spacing - 0.5);
      sum0 += sample_mip_level<kRepeatPow2>(levels_, texture_.sampling, uv, s.lookup, choice.level0, c.fetches);
      if (blend) {
        sum1 += sample_mip_level<kRepeatPow2>(levels_, texture_.sampling, uv, s.lookup, choice.level1, c.fetches);
      }
    }
  }
  [[gnu::always_inline]] static glm::vec4 average(const Setup& s, const glm::vec4& sum0, const glm::vec4& sum1) {
    const LevelChoice& choice = s.lookup.levels;
    return (blends_levels(choice) ? blend_levels(choice, sum0, sum1) : sum0) / static_cast<float>(s.n);
  }
  // Step 3 where every level repeats with power-of-two sides (repeat_pow2_), four probes at a
  // time (texel_lanes.h): probe()'s numbers, summed in the same order.
  glm::vec4 probe_lanes(const Footprint& f, const Setup& s, SampleCounters& c) const;

  const Texture& texture_;
  LodOptions lod_;
  int max_aniso_;
  std::vector<TextureLevel> levels_;
  bool repeat_pow2_;
};

[[gnu::always_inline]] inline glm::vec4 Anisotropic::probe_lanes(const Footprint& f, const Setup& s,
                                                                 SampleCounters& c) const {
  using F64 = texel_lanes::Lanes<4>::F64;
  using I32 = texel_lanes::Lanes<4>::I32;
  const LevelChoice& choice = s.lookup.levels;
  const bool blend = blends_levels(choice);
  const TextureLevel& l0 = levels_[std::size_t(choice.level0)];
  const TextureLevel& l1 = levels_[std::size_t(choice.level1)];
  const I32 w0 = I32{} + l0.width, h0 = I32{} + l0.height, w1 = I32{} + l1.width, h1 = I32{} + l1.height;
  const F64 shift = F64{} + 0.5;  // bilinear: aniso's probes are trilinear
  const double spacing = 1.0 / s.n;
  glm::vec4 sum0(0.0f), sum1(0.0f);
  int k = 0;
  for (; k + 4 <= s.n; k += 4) {
    const F64 t = (F64{double(k), double(k + 1), double(k + 2), double(k + 3)} + 0.5) * spacing - 0.5;
    const F64 u = f.uv.x + s.major.x * t, v = f.uv.y + s.major.y * t;
    texel_lanes::Taps t0, t1{};  // t1 set where blend: {} for GCC's maybe-uninitialized
    if (!texel_lanes::repeat_pow2_taps(u, v, w0, h0, shift, t0) ||
        (blend && !texel_lanes::repeat_pow2_taps(u, v, w1, h1, shift, t1))) {
      break;  // the rest one by one
    }
    for (int m = 0; m < 4; ++m) sum0 += texel_lanes::vec4_of(texel_lanes::bilinear(l0.texels.data(), t0, m));
    if (blend) {
      for (int m = 0; m < 4; ++m) sum1 += texel_lanes::vec4_of(texel_lanes::bilinear(l1.texels.data(), t1, m));
    }
    c.fetches.texels += blend ? 32 : 16;
  }
  probe_sums<true>(f, s, k, sum0, sum1, c);
  return average(s, sum0, sum1);
}

// Two passes over batches of the run, as the mip modes do: every setup (its log2), then the
// probes; compiled per instruction set (common/vector_clones.h).
CGW_VECTOR_CLONES void anisotropic_run(const Anisotropic& filter, const FootprintRun& footprints,
                                       RunResults& out) noexcept {
  std::array<Anisotropic::Setup, Anisotropic::kBatch> setups;
  std::array<SampleCounters, Anisotropic::kBatch> counters;
  for (std::size_t b = 0; b < footprints.size(); b += Anisotropic::kBatch) {
    const std::size_t n = std::min(Anisotropic::kBatch, footprints.size() - b);
    for (std::size_t k = 0; k < n; ++k) {
      counters[k] = {};
      setups[k] = filter.setup(footprints[b + k], counters[k]);
    }
    for (std::size_t k = 0; k < n; ++k) {
      const glm::vec4 texel = filter.repeat_pow2_ ? filter.probe_lanes(footprints[b + k], setups[k], counters[k])
                                                  : filter.probe(footprints[b + k], setups[k], counters[k]);
      out.record(b + k, texel, counters[k]);
    }
  }
}

void Anisotropic::sample_run(const FootprintRun& footprints, RunResults& out) const {
  anisotropic_run(*this, footprints, out);
}

}  // namespace

TextureFilterInfo anisotropic_info() {
  return {"aniso", "trilinear probes along the footprint's major axis, level from the minor axis",
          mip_filter_option_specs(
              {{"max-aniso", "most trilinear probes per sample (OpenGL MAX_ANISOTROPY), 1 to 256", "16", {}}}),
          [](const OptionValues& v, const Texture& t) {
            const int max_aniso = static_cast<int>(whole_number_option("aniso", v, "max-aniso", 1, kMaxAnisoLimit));
            return std::make_unique<Anisotropic>(t, parse_mip_build_options(v), parse_lod_options("aniso", v),
                                                 max_aniso);
          }};
}

}  // namespace cgw
