// ripmap (course ch. 8, HP's "Ripmapping"): levels downsampled in u and v separately, so a
// footprint long in one texture axis finds a rectangular level that fits it:
//   1. level (a, b) has the base's width halved a times and height halved b times (memory ~4x),
//   2. lambda_u = log2(max(|du/dx|, |du/dy|) w) + bias, likewise lambda_v, each clamped,
//   3. bilinear lookups in the four levels around (lambda_u, lambda_v), blended bilinearly.
// It is anisotropic only along the texture axes: a footprint rolled 45 degrees has both extents
// large and blurs like trilinear.
#include <algorithm>
#include <cmath>

#include "texture/mip_sampling.h"
#include "texture/registry.h"

namespace cgw {
namespace {

class Ripmap final : public TextureFilter {
 public:
  Ripmap(const Texture& t, const MipBuildOptions& build, const LodOptions& lod)
      : texture_(t), lod_(lod) {
    // Column a of the grid: width halved a times; each column then halves its height.
    TextureLevel column = texture_.base();
    for (;;) {
      std::vector<TextureLevel> levels{column};
      TextureLevel current = column;
      while (current.height > 1) {
        current = resample_axis(current, 1, next_level_side(current.height), build.kernel,
                                t.sampling.wrap_t);
        levels.push_back(current);
      }
      grid_.push_back(std::move(levels));
      if (column.width == 1) break;
      column =
          resample_axis(column, 0, next_level_side(column.width), build.kernel, t.sampling.wrap_s);
    }
  }

  glm::vec4 sample(const Footprint& f, SampleCounters& c) const override {
    const int w = texture_.base().width, h = texture_.base().height;
    const double ru = std::max(std::abs(f.duv_dx.x), std::abs(f.duv_dy.x)) * w;
    const double rv = std::max(std::abs(f.duv_dx.y), std::abs(f.duv_dy.y)) * h;
    const auto lod = [&](double rho) { return rho > 0 ? std::log2(rho) : lod_.min_lod; };
    const double lu = std::max(0.0, clamp_lod(lod(ru), lod_));
    const double lv = std::max(0.0, clamp_lod(lod(rv), lod_));
    c.lod = static_cast<float>(std::max(lu, lv));
    const LevelChoice a = linear_levels(lu, static_cast<int>(grid_.size()) - 1);
    const auto in_column = [&](int column) {
      const std::vector<TextureLevel>& levels = grid_[static_cast<std::size_t>(column)];
      const LevelChoice b = linear_levels(lv, static_cast<int>(levels.size()) - 1);
      const auto probe = [&](int row) {
        ++c.probes;
        return sample_bilinear(levels[static_cast<std::size_t>(row)], texture_.sampling, f.uv,
                               c.fetches);
      };
      const glm::vec4 t0 = probe(b.level0);
      return b.weight1 == 0.0f ? t0 : (1.0f - b.weight1) * t0 + b.weight1 * probe(b.level1);
    };
    const glm::vec4 t0 = in_column(a.level0);
    return a.weight1 == 0.0f ? t0 : (1.0f - a.weight1) * t0 + a.weight1 * in_column(a.level1);
  }

  std::size_t memory_bytes() const override {
    std::size_t bytes = 0;
    for (const auto& column : grid_) bytes += total_bytes(column);
    return bytes;
  }

 private:
  const Texture& texture_;
  LodOptions lod_;
  std::vector<std::vector<TextureLevel>> grid_;  // grid_[a][b]
};

}  // namespace

TextureFilterInfo ripmap_info() {
  std::vector<OptionSpec> options = mip_filter_option_specs();
  std::erase_if(options,
                [](const OptionSpec& o) { return o.name == "gamma"; });  // always linear light
  return {.name = "ripmap",
          .summary = "u and v downsampled separately; four bilinear lookups blended",
          .options = std::move(options),
          .create = [](const OptionValues& v, const Texture& t) {
            return std::make_unique<Ripmap>(t, parse_mip_build_options(v),
                                            parse_lod_options("ripmap", v));
          }};
}

}  // namespace cgw
