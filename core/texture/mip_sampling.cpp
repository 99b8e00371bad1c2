#include "texture/mip_sampling.h"

namespace cgw {

glm::vec4 sample_mip(const std::vector<TextureLevel>& levels, const TextureSampling& sampling,
                     glm::dvec2 uv, double lambda, MipMode mode, SampleCounters& counters,
                     MagSwitch mag_switch) {
  const bool nearest_texel = mode == MipMode::nearest_mip_nearest || mode == MipMode::nearest_mip_linear;
  const bool linear_mip = mode == MipMode::nearest_mip_linear || mode == MipMode::trilinear;
  const double c = nearest_texel && mag_switch == MagSwitch::spec ? 0.5 : 0.0;
  counters.lod = static_cast<float>(lambda);
  ++counters.probes;
  if (lambda <= c) return sample_bilinear(levels[0], sampling, uv, counters.fetches);

  const int last = static_cast<int>(levels.size()) - 1;
  const LevelChoice choice = linear_mip ? linear_levels(lambda, last) : nearest_level(lambda, last);
  const auto texel = [&](int level) {
    const TextureLevel& l = levels[static_cast<std::size_t>(level)];
    return nearest_texel ? sample_nearest(l, sampling, uv, counters.fetches)
                         : sample_bilinear(l, sampling, uv, counters.fetches);
  };
  const glm::vec4 t0 = texel(choice.level0);
  if (choice.level1 == choice.level0 || choice.weight1 == 0.0f) return t0;
  return (1.0f - choice.weight1) * t0 + choice.weight1 * texel(choice.level1);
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
