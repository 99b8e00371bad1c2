// ewa: elliptical weighted average (Heckbert 1989; Greene and Heckbert 1986), the quality
// reference of the family, in the form pbrt-v3/v4 describe, with three differences measured in
// docs/measurements/texture-history.md ("Why ewa lost to aniso"):
//   1. the ellipse spanned by the two derivative vectors, with its true semi-axes (J's singular
//      values; pbrt takes the shorter derivative vector as the minor axis, which on a rolled
//      view is far longer than the ellipse's minor axis and picks a level too coarse); its
//      eccentricity is limited to max-aniso by lengthening the minor axis,
//   2. the minor axis picks the level: lambda = log2(minor axis in base texels / minor-texels)
//      + bias, so on the finer level read the minor axis spans minor-texels to twice that
//      (pbrt: 1 to 2, where the level's own box prefilter is as wide as the footprint); the
//      two levels around lambda are each filtered and blended,
//   3. in a level, the implicit ellipse A s^2 + B s t + C t^2 < 1 (with 1 texel added to each
//      axis for reconstruction) is scanned over its bounding box; each texel inside is weighted
//      by the Gaussian of r^2 = A s^2 + B s t + C t^2 (gaussian_weight.h; gauss-alpha = 6 gives it
//      the pixel box's variance, pbrt's 2 is 1.6 times wider), read from a table of kWeights
//      entries.
#include <algorithm>
#include <cmath>
#include <vector>

#include "texture/gaussian_weight.h"
#include "texture/mip_sampling.h"
#include "texture/registry.h"
#include "texture/wrap.h"

namespace cgw {
namespace {

constexpr int kWeights =
    128;  // 4096 entries change no RMSE on the shipped scenes by more than 1e-4
constexpr std::int64_t kMaxAnisoLimit = 256;
constexpr double kMinAlpha = 0.5,
                 kMaxAlpha = 32.0;  // beyond: nearly flat over the disc, or nearly a point
constexpr double kMaxMinorTexels = 16.0;
// Texels one ellipse may scan; beyond it (a max-lod clamp holding a huge footprint on a fine
// level) the next coarser level is used instead.
constexpr double kMaxTexelsPerEllipse = 65536.0;
// The coarsest level's scan box: two of its periods each side of the centre, past which a
// repeated (or clamped) level only adds more of the same texels.
constexpr double kCoarsestPeriods = 2.0;

std::vector<float> weight_table(double alpha) {
  std::vector<float> t(kWeights);
  for (int k = 0; k < kWeights; ++k) {
    const double r2 = static_cast<double>(k) / (kWeights - 1);
    t[static_cast<std::size_t>(k)] = static_cast<float>(gaussian_pixel_weight(r2, alpha));
  }
  return t;
}

// The semi-axes of the ellipse x = J c, |c| <= 1, J's columns the footprint's axes: J's singular
// values along the eigenvectors of J J^T (the ellipse Heckbert 1989 filters over).
struct Ellipse {
  glm::dvec2 major{0.0}, minor{0.0};
};
Ellipse principal_axes(glm::dvec2 a, glm::dvec2 b) {
  const double xx = a.x * a.x + b.x * b.x, yy = a.y * a.y + b.y * b.y, xy = a.x * a.y + b.x * b.y;
  const double mean = (xx + yy) / 2, half_gap = std::hypot((xx - yy) / 2, xy);
  const double l1 = mean + half_gap, l2 = std::max(0.0, mean - half_gap);
  glm::dvec2 e1 = xx >= yy ? glm::dvec2(l1 - yy, xy) : glm::dvec2(xy, l1 - xx);
  const double len = glm::length(e1);
  e1 = len > 0 ? e1 / len : glm::dvec2(1, 0);
  const glm::dvec2 e2(-e1.y, e1.x);
  return {e1 * std::sqrt(l1), e2 * std::sqrt(l2)};
}

class Ewa final : public TextureFilter {
 public:
  Ewa(const Texture& t, const MipBuildOptions& build, const LodOptions& lod, double max_aniso,
      double alpha, double minor_texels)
      : texture_(t),
        lod_(lod),
        max_aniso_(max_aniso),
        minor_texels_(minor_texels),
        weights_(weight_table(alpha)),
        levels_(build_mip_levels(t, build)) {}

  glm::vec4 sample(const Footprint& f, SampleCounters& c) const override {
    const TexelAxes a = texel_axes(f, texture_.base().width, texture_.base().height);
    const Ellipse e = principal_axes(a.x, a.y);
    glm::dvec2 major = e.major, minor = e.minor;
    const double major_len = glm::length(major);
    double minor_len = glm::length(minor);
    if (minor_len * max_aniso_ < major_len) {
      const glm::dvec2 dir =
          minor_len > 0 ? minor / minor_len : glm::dvec2(-major.y, major.x) / major_len;
      minor_len = major_len / max_aniso_;  // lengthen the minor axis
      minor = dir * minor_len;
    }
    const double lambda = std::max(
        0.0, clamp_lod(minor_len > 0 ? std::log2(minor_len / minor_texels_) : lod_.min_lod, lod_));
    c.lod = static_cast<float>(lambda);
    const LevelChoice choice = linear_levels(lambda, static_cast<int>(levels_.size()) - 1);
    const glm::vec4 t0 = in_level(choice.level0, f.uv, major, minor, c);
    if (choice.weight1 == 0.0f) return t0;
    return (1.0f - choice.weight1) * t0 +
           choice.weight1 * in_level(choice.level1, f.uv, major, minor, c);
  }
  std::size_t memory_bytes() const override { return total_bytes(levels_); }

 private:
  // d0, d1 span the ellipse in base-level texels.
  glm::vec4 in_level(int index, glm::dvec2 uv, glm::dvec2 d0, glm::dvec2 d1,
                     SampleCounters& c) const {
    ++c.probes;
    const TextureLevel& level = levels_[static_cast<std::size_t>(index)];
    const glm::dvec2 size(level.width, level.height);
    const glm::dvec2 to_level = size / glm::dvec2(texture_.base().width, texture_.base().height);
    glm::dvec2 st = uv * size - 0.5;
    d0 *= to_level;
    d1 *= to_level;
    double A = d0.y * d0.y + d1.y * d1.y + 1;
    double B = -2 * (d0.x * d0.y + d1.x * d1.y);
    double C = d0.x * d0.x + d1.x * d1.x + 1;
    const double inv_f = 1 / (A * C - B * B * 0.25);
    A *= inv_f;
    B *= inv_f;
    C *= inv_f;
    const double det = -B * B + 4 * A * C;
    const double inv_det = 1 / det;
    double half_s = 2 * inv_det * std::sqrt(det * C), half_t = 2 * inv_det * std::sqrt(A * det);
    const bool coarser_exists = index + 1 < static_cast<int>(levels_.size());
    if (!((2 * half_s + 1) * (2 * half_t + 1) <= kMaxTexelsPerEllipse) && coarser_exists) {
      --c.probes;
      return in_level(index + 1, uv, d0 / to_level, d1 / to_level, c);
    }
    // Only the coarsest level gets here with a bigger ellipse (a uv range of 1e9 across a pixel):
    // it is read within kCoarsestPeriods of the level's size around its centre, where a level of
    // a texel or two has repeated (or clamped to one value) over and over, and the centre is moved
    // into range so the integer indices below stay small.
    half_s = std::min(half_s, kCoarsestPeriods * level.width + 1.0);
    half_t = std::min(half_t, kCoarsestPeriods * level.height + 1.0);
    st.x = canonical_texel_centre(st.x, level.width, texture_.sampling.wrap_s, half_s);
    st.y = canonical_texel_centre(st.y, level.height, texture_.sampling.wrap_t, half_t);
    if (!std::isfinite(st.x) || !std::isfinite(st.y) || !std::isfinite(half_s) ||
        !std::isfinite(half_t)) {
      return sample_bilinear(level, texture_.sampling, uv, c.fetches);
    }
    const int s0 = static_cast<int>(std::ceil(st.x - half_s)),
              s1 = static_cast<int>(std::floor(st.x + half_s));
    const int t0 = static_cast<int>(std::ceil(st.y - half_t)),
              t1 = static_cast<int>(std::floor(st.y + half_t));
    glm::vec4 sum(0.0f);
    float total = 0.0f;
    for (int t = t0; t <= t1; ++t) {
      const double tt = t - st.y;
      for (int s = s0; s <= s1; ++s) {
        const double ss = s - st.x;
        const double r2 = A * ss * ss + B * ss * tt + C * tt * tt;
        if (r2 >= 1) continue;
        const float w =
            weights_[static_cast<std::size_t>(std::min(r2 * (kWeights - 1), kWeights - 1.0))];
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
  double minor_texels_;
  std::vector<float> weights_;
  std::vector<TextureLevel> levels_;
};

}  // namespace

TextureFilterInfo ewa_info() {
  return {
      .name = "ewa",
      .summary = "elliptical weighted average with a Gaussian weight table (the quality reference)",
      .options = mip_filter_option_specs(
          {{"max-aniso",
            "largest ellipse eccentricity before the minor axis is lengthened, 1 to 256",
            "16",
            {}},
           {"gauss-alpha",
            "Gaussian weight exp(-alpha r^2) - exp(-alpha): 6 has the pixel box's variance, "
            "2 is pbrt's wider one; 0.5 to 32",
            "6",
            {}},
           {"minor-texels",
            "texels the ellipse's minor axis spans at least on the finer level read "
            "(1 is pbrt's level choice; each doubling doubles the fetches), 1 to 16",
            "2",
            {}}}),
      .create = [](const OptionValues& v, const Texture& t) {
        const auto max_aniso =
            static_cast<double>(whole_number_option("ewa", v, "max-aniso", 1, kMaxAnisoLimit));
        return std::make_unique<Ewa>(t, parse_mip_build_options(v), parse_lod_options("ewa", v),
                                     max_aniso,
                                     number_option("ewa", v, "gauss-alpha", kMinAlpha, kMaxAlpha),
                                     number_option("ewa", v, "minor-texels", 1, kMaxMinorTexels));
      }};
}

}  // namespace cgw
