// aniso: footprint assembly as in EXT_texture_filter_anisotropic (course ch. 8, "unconstrained
// anisotropic filtering": cover the footprint with several squares instead of one):
//   1. the footprint's axes in base texels: P_x = |d(u w, v h)/dx|, P_y likewise,
//   2. N = min(ceil(P_max / P_min), max-aniso) probes; lambda = log2(P_max / N) + bias, clamped:
//      the minor axis picks the level,
//   3. N trilinear probes spaced evenly along the major axis (the line of anisotropy, any
//      orientation), centred on the sample point, averaged with equal weights (a box along
//      the line, like the pixel's own box).
#include <algorithm>
#include <cmath>

#include "texture/mip_sampling.h"
#include "texture/registry.h"

namespace cgw {
namespace {

constexpr std::int64_t kMaxAnisoLimit = 256;

class Anisotropic final : public TextureFilter {
 public:
  Anisotropic(const Texture& t, const MipBuildOptions& build, const LodOptions& lod, int max_aniso)
      : texture_(t), lod_(lod), max_aniso_(max_aniso), levels_(build_mip_levels(t, build)) {}

  glm::vec4 sample(const Footprint& f, SampleCounters& c) const override {
    const TexelAxes a = texel_axes(f, texture_.base().width, texture_.base().height);
    const double px = glm::length(a.x), py = glm::length(a.y);
    const double p_max = std::max(px, py), p_min = std::min(px, py);
    const int n = p_min > 0 ? std::clamp(static_cast<int>(std::ceil(p_max / p_min)), 1, max_aniso_)
                            : (p_max > 0 ? max_aniso_ : 1);
    const double lambda = clamp_lod(p_max > 0 ? std::log2(p_max / n) : lod_.min_lod, lod_);
    const glm::dvec2 major = px >= py ? f.duv_dx : f.duv_dy;
    // Every probe has the same lambda: its levels are chosen once.
    const MipLookup lookup = mip_lookup(static_cast<int>(levels_.size()), lambda, MipMode::trilinear);
    c.lod = static_cast<float>(lambda);
    c.probes += static_cast<std::uint64_t>(n);
    glm::vec4 sum(0.0f);
    for (int k = 0; k < n; ++k) {
      const glm::dvec2 uv = f.uv + major * ((k + 0.5) / n - 0.5);
      sum += sample_mip_lookup(levels_, texture_.sampling, uv, lookup, c.fetches);
    }
    return sum / static_cast<float>(n);
  }
  std::size_t memory_bytes() const override { return total_bytes(levels_); }

 private:
  const Texture& texture_;
  LodOptions lod_;
  int max_aniso_;
  std::vector<TextureLevel> levels_;
};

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
