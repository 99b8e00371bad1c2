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
      : texture_(t),
        lod_(lod),
        max_aniso_(max_aniso),
        levels_(build_mip_levels(t, build)),
        repeat_pow2_(all_repeat_power_of_two(levels_, t.sampling)) {}

  glm::vec4 sample(const Footprint& f, SampleCounters& c) const override {
    return probe(f, setup(f, c), c);
  }
  void sample_run(const FootprintRun& footprints, RunResults& out) const override;
  std::size_t memory_bytes() const override { return total_bytes(levels_); }

  // The rest is public for the run loops (aniso_run_lanes.inc); the class is this file's alone.
  static constexpr std::size_t kBatch = 32;
  struct Setup {
    int n = 1;            // probes
    glm::dvec2 major{0};  // the line of anisotropy, in uv
    MipLookup lookup;     // every probe has the same lambda: its levels are chosen once
  };
  // Steps 1 and 2.
  Setup setup(const Footprint& f, SampleCounters& c) const {
    const TexelAxes a = texel_axes(f, texture_.base().width, texture_.base().height);
    const double px = glm::length(a.x), py = glm::length(a.y);
    const double p_max = std::max(px, py), p_min = std::min(px, py);
    // The ratio is compared before it is cast: a footprint of 1e300 texels makes it inf or NaN.
    const double ratio = p_max / p_min;
    const int n = p_min > 0 ? (ratio < max_aniso_ ? std::max(1, static_cast<int>(std::ceil(ratio)))
                                                  : max_aniso_)
                            : (p_max > 0 ? max_aniso_ : 1);
    const double lambda = clamp_lod(p_max > 0 ? std::log2(p_max / n) : lod_.min_lod, lod_);
    c.lod = static_cast<float>(lambda);
    c.probes += static_cast<std::uint64_t>(n);
    return {n, px >= py ? f.duv_dx : f.duv_dy,
            mip_lookup(static_cast<int>(levels_.size()), lambda, MipMode::trilinear)};
  }
  // Step 3, for any texture (probe_lanes in aniso_run_lanes.inc is the repeat / power-of-two case).
  glm::vec4 probe(const Footprint& f, const Setup& s, SampleCounters& c) const {
    glm::vec4 sum0(0.0f), sum1(0.0f);  // of level0's and level1's texels
    probe_sums<false>(f, s, 0, sum0, sum1, c);
    return average(s, sum0, sum1);
  }
  // Probes k0..n-1, one at a time, added to the two levels' sums. Always inlined, so that each
  // run loop (and each clone of one) gets its own copy (common/vector_clones.h).
  template <bool kRepeatPow2>
  [[gnu::always_inline]] void probe_sums(const Footprint& f, const Setup& s, int k0,
                                         glm::vec4& sum0, glm::vec4& sum1,
                                         SampleCounters& c) const {
    const LevelChoice& choice = s.lookup.levels;
    const bool blend = blends_levels(choice);
    const double spacing = 1.0 / s.n;  // probe k at (k + 1/2) / n - 1/2 of the major axis
    for (int k = k0; k < s.n; ++k) {
      const glm::dvec2 uv = f.uv + s.major * ((k + 0.5) * spacing - 0.5);
      sum0 += sample_mip_level<kRepeatPow2>(levels_, texture_.sampling, uv, s.lookup, choice.level0,
                                            c.fetches);
      if (blend) {
        sum1 += sample_mip_level<kRepeatPow2>(levels_, texture_.sampling, uv, s.lookup,
                                              choice.level1, c.fetches);
      }
    }
  }
  [[gnu::always_inline]] static glm::vec4 average(const Setup& s, const glm::vec4& sum0,
                                                  const glm::vec4& sum1) {
    const LevelChoice& choice = s.lookup.levels;
    return (blends_levels(choice) ? blend_levels(choice, sum0, sum1) : sum0) /
           static_cast<float>(s.n);
  }

  const Texture& texture_;
  LodOptions lod_;
  int max_aniso_;
  std::vector<TextureLevel> levels_;
  bool repeat_pow2_;
};

// The run loops, four lanes for the clones below and eight for AVX-512 (compiled for it).
namespace aniso_lanes_four {
namespace lanes = texel_lanes;
#include "texture/aniso_run_lanes.inc"
}  // namespace aniso_lanes_four
CGW_VECTOR_CLONES void anisotropic_run_four(const Anisotropic& filter,
                                            const FootprintRun& footprints,
                                            RunResults& out) noexcept {
  aniso_lanes_four::run_lanes<4>(filter, footprints, out);
}
#if CGW_HAS_WIDE_LANES
CGW_BEGIN_WIDE_LANES
namespace aniso_lanes_eight {
namespace lanes = texel_lanes_wide;
#include "texture/aniso_run_lanes.inc"
}  // namespace aniso_lanes_eight
void anisotropic_run_eight(const Anisotropic& filter, const FootprintRun& footprints,
                           RunResults& out) noexcept {
  aniso_lanes_eight::run_lanes<8>(filter, footprints, out);
}
CGW_END_WIDE_LANES
#endif

void Anisotropic::sample_run(const FootprintRun& footprints, RunResults& out) const {
#if CGW_HAS_WIDE_LANES
  if (wide_lanes_enabled()) return anisotropic_run_eight(*this, footprints, out);
#endif
  anisotropic_run_four(*this, footprints, out);
}

}  // namespace

TextureFilterInfo aniso_info() {
  return {.name = "aniso",
          .summary = "trilinear probes along the footprint's major axis, level from the minor axis",
          .options = mip_filter_option_specs(
              {{"max-aniso",
                "most trilinear probes per sample (OpenGL MAX_ANISOTROPY), 1 to 256",
                "16",
                {}}}),
          .create = [](const OptionValues& v, const Texture& t) {
            const int max_aniso =
                static_cast<int>(whole_number_option("aniso", v, "max-aniso", 1, kMaxAnisoLimit));
            return std::make_unique<Anisotropic>(t, parse_mip_build_options(v),
                                                 parse_lod_options("aniso", v), max_aniso);
          }};
}

}  // namespace cgw
