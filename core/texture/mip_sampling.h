// Sampling a mip-map at a given level of detail, OpenGL 4.6 section 8.14-8.14.3:
//   1. lambda <= c: magnification, bilinear on level 0 (the magnification filter is LINEAR,
//      OpenGL's default; c = 1/2 for the NEAREST_MIPMAP_* minification filters, else 0),
//   2. otherwise the minification filter: texel filter (nearest or bilinear) in the level(s)
//      chosen by mip filter (nearest level, or the two levels around lambda blended).
// Shared by the four mip modes, the anisotropic probes and the option parsing of every filter
// that builds levels.
#pragma once

#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "common/options.h"
#include "texture/mip_pyramid.h"
#include "texture/texture_filter.h"

namespace cgw {

enum class MipMode { nearest_mip_nearest, linear_mip_nearest, nearest_mip_linear, trilinear };
// spec: c as above; zero: c = 0 for every mode, as Mesa's llvmpipe does (to compare with it).
enum class MagSwitch { spec, zero };

glm::vec4 sample_mip(const std::vector<TextureLevel>& levels, const TextureSampling& sampling,
                     glm::dvec2 uv, double lambda, MipMode mode, SampleCounters& counters,
                     MagSwitch mag_switch = MagSwitch::spec);

// --mip-kernel box|gauss|lanczos and --gamma correct|ignore, for every filter that builds levels.
std::vector<OptionSpec> mip_build_option_specs();
// mip_build_option_specs() and lod_option_specs(), then `extra`: the options of a filter that
// builds levels and picks them by LOD.
std::vector<OptionSpec> mip_filter_option_specs(std::vector<OptionSpec> extra = {});
MipBuildOptions parse_mip_build_options(const OptionValues& values);

}  // namespace cgw
