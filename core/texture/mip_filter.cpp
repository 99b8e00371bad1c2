// The one class behind the four mip-map filters (nearest_mip_nearest.cpp, linear_mip_nearest.cpp,
// nearest_mip_linear.cpp, trilinear.cpp): a level pyramid and the shared mip sampling.
#include "texture/mip_filter.h"

#include "texture/mip_sampling.h"

namespace cgw {
namespace {

class Mipmap final : public TextureFilter {
 public:
  Mipmap(const Texture& t, MipMode mode, const MipBuildOptions& build, const LodOptions& lod,
         bool approximate, MagSwitch mag_switch)
      : texture_(t),
        setup_{mode, mag_switch, lod, approximate, t.base().width, t.base().height},
        levels_(build_mip_levels(t, build)) {
    setup_.repeat_pow2 = all_repeat_power_of_two(levels_, t.sampling);
  }
  glm::vec4 sample(const Footprint& f, SampleCounters& c) const override {
    return sample_mip(levels_, texture_.sampling, f.uv, setup_.lambda(f), setup_.mode, c,
                      setup_.mag_switch);
  }
  void sample_run(const FootprintRun& footprints, RunResults& out) const override {
    sample_mip_run(levels_, texture_.sampling, setup_, footprints, out);
  }
  std::size_t memory_bytes() const override { return total_bytes(levels_); }

 private:
  const Texture& texture_;
  MipSamplingSetup setup_;
  std::vector<TextureLevel> levels_;
};

}  // namespace

TextureFilterInfo mip_filter_info(std::string name, std::string summary, MipMode mode) {
  std::vector<OptionSpec> options =
      mip_filter_option_specs({{"lod-log2",
                                "exact: lambda = log2(rho); llvmpipe: Mesa llvmpipe's "
                                "piecewise-linear log2 of rho^2 (to compare with that GL)",
                                "exact",
                                {"exact", "llvmpipe"}},
                               {"mag-switch",
                                "spec: magnification below c = 1/2 for NEAREST_MIPMAP_* (OpenGL "
                                "4.6 8.14.2); zero: c = 0 always, as llvmpipe does",
                                "spec",
                                {"spec", "zero"}}});
  return {.name = name,
          .summary = std::move(summary),
          .options = std::move(options),
          .create = [name, mode](const OptionValues& v, const Texture& t) {
            return std::make_unique<Mipmap>(
                t, mode, parse_mip_build_options(v), parse_lod_options(name, v),
                v.at("lod-log2") == "llvmpipe",
                v.at("mag-switch") == "zero" ? MagSwitch::zero : MagSwitch::spec);
          }};
}

}  // namespace cgw
