#include "texture/mip_sampling.h"

namespace cgw {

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
