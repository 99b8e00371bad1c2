// ewa: elliptical weighted average (Heckbert 1989; Greene and Heckbert 1986), the quality
// reference of the family, in the form pbrt-v3/v4 describe:
//   1. the ellipse spanned by the two derivative vectors; its eccentricity is limited to
//      max-aniso by lengthening the minor axis (bounds the texels read per sample),
//   2. the minor axis picks the level: lambda = log2(minor axis in base texels) + bias, and the
//      two levels around it are each filtered and blended,
//   3. in a level, the implicit ellipse A s^2 + B s t + C t^2 < 1 (with 1 texel added to each
//      axis for reconstruction) is scanned over its bounding box; each texel inside is weighted
//      by a Gaussian of r^2 = A s^2 + B s t + C t^2, read from a table of kWeights entries.
#include <algorithm>
#include <array>
#include <cmath>

#include "texture/mip_sampling.h"
#include "texture/registry.h"
#include "texture/wrap.h"

namespace cgw {
namespace {

constexpr int kWeights = 128;
constexpr double kGaussAlpha = 2.0;  // exp(-alpha r^2) - exp(-alpha): falls to 0 at r = 1
constexpr std::int64_t kMaxAnisoLimit = 256;
// Texels one ellipse may scan; beyond it (a max-lod clamp holding a huge footprint on a fine
// level) the next coarser level is used instead.
constexpr double kMaxTexelsPerEllipse = 65536.0;

const std::array<float, kWeights>& weight_table() {
  static const std::array<float, kWeights> table = [] {
    std::array<float, kWeights> t{};
    for (int k = 0; k < kWeights; ++k) {
      const double r2 = static_cast<double>(k) / (kWeights - 1);
      t[static_cast<std::size_t>(k)] = static_cast<float>(std::exp(-kGaussAlpha * r2) - std::exp(-kGaussAlpha));
    }
    return t;
  }();
  return table;
}

class Ewa final : public TextureFilter {
 public:
  Ewa(const Texture& t, const MipBuildOptions& build, const LodOptions& lod, double max_aniso)
      : texture_(t), lod_(lod), max_aniso_(max_aniso), levels_(build_mip_levels(t, build)) {}

  glm::vec4 sample(const Footprint& f, SampleCounters& c) const override {
    glm::dvec2 major = f.duv_dx, minor = f.duv_dy;
    if (glm::length(minor) > glm::length(major)) std::swap(major, minor);
    const double major_len = glm::length(major);
    double minor_len = glm::length(minor);
    if (minor_len * max_aniso_ < major_len && minor_len > 0) {
      minor *= major_len / max_aniso_ / minor_len;  // lengthen the minor axis
      minor_len = major_len / max_aniso_;
    }
    if (minor_len == 0) minor_len = major_len / max_aniso_;
    const int base_side = std::max(texture_.base().width, texture_.base().height);
    const double lambda = std::max(
        0.0, clamp_lod(minor_len > 0 ? std::log2(minor_len * base_side) : lod_.min_lod, lod_));
    c.lod = static_cast<float>(lambda);
    const LevelChoice choice = linear_levels(lambda, static_cast<int>(levels_.size()) - 1);
    const glm::vec4 t0 = in_level(choice.level0, f.uv, major, minor, c);
    if (choice.weight1 == 0.0f) return t0;
    return (1.0f - choice.weight1) * t0 + choice.weight1 * in_level(choice.level1, f.uv, major, minor, c);
  }
  std::size_t memory_bytes() const override { return total_bytes(levels_); }

 private:
  glm::vec4 in_level(int index, glm::dvec2 uv, glm::dvec2 d0, glm::dvec2 d1, SampleCounters& c) const {
    ++c.probes;
    const TextureLevel& level = levels_[static_cast<std::size_t>(index)];
    const glm::dvec2 size(level.width, level.height);
    const glm::dvec2 st = uv * size - 0.5;
    d0 *= size;
    d1 *= size;
    double A = d0.y * d0.y + d1.y * d1.y + 1;
    double B = -2 * (d0.x * d0.y + d1.x * d1.y);
    double C = d0.x * d0.x + d1.x * d1.x + 1;
    const double inv_f = 1 / (A * C - B * B * 0.25);
    A *= inv_f;
    B *= inv_f;
    C *= inv_f;
    const double det = -B * B + 4 * A * C;
    const double inv_det = 1 / det;
    const double half_s = 2 * inv_det * std::sqrt(det * C), half_t = 2 * inv_det * std::sqrt(A * det);
    const bool coarser_exists = index + 1 < static_cast<int>(levels_.size());
    if ((2 * half_s + 1) * (2 * half_t + 1) > kMaxTexelsPerEllipse && coarser_exists) {
      --c.probes;
      return in_level(index + 1, uv, d0 / size, d1 / size, c);
    }
    const int s0 = static_cast<int>(std::ceil(st.x - half_s)), s1 = static_cast<int>(std::floor(st.x + half_s));
    const int t0 = static_cast<int>(std::ceil(st.y - half_t)), t1 = static_cast<int>(std::floor(st.y + half_t));
    const auto& weights = weight_table();
    glm::vec4 sum(0.0f);
    float total = 0.0f;
    for (int t = t0; t <= t1; ++t) {
      const double tt = t - st.y;
      for (int s = s0; s <= s1; ++s) {
        const double ss = s - st.x;
        const double r2 = A * ss * ss + B * ss * tt + C * tt * tt;
        if (r2 >= 1) continue;
        const float w = weights[static_cast<std::size_t>(std::min(r2 * kWeights, kWeights - 1.0))];
        sum += w * fetch_texel(level, texture_.sampling, s, t, c.fetches);
        total += w;
      }
    }
    // The "+1" above makes the ellipse at least a texel wide, so some texel always lies inside.
    return total > 0 ? sum / total : sample_bilinear(level, texture_.sampling, uv, c.fetches);
  }

  const Texture& texture_;
  LodOptions lod_;
  double max_aniso_;
  std::vector<TextureLevel> levels_;
};

}  // namespace

TextureFilterInfo ewa_info() {
  return {"ewa", "elliptical weighted average with a Gaussian weight table (the quality reference)",
          mip_filter_option_specs({{"max-aniso",
                                    "largest ellipse eccentricity before the minor axis is lengthened, 1 to 256",
                                    "16",
                                    {}}}),
          [](const OptionValues& v, const Texture& t) {
            return std::make_unique<Ewa>(t, parse_mip_build_options(v), parse_lod_options("ewa", v),
                                         static_cast<double>(whole_number_option("ewa", v, "max-aniso", 1, kMaxAnisoLimit)));
          }};
}

}  // namespace cgw
