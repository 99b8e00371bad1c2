// The texture-filtering family's registry. The CLI, the bench, the GUI and the tests iterate it;
// none of them lists filters by hand. One line per filter in registry.cpp.
#pragma once

#include <string>
#include <string_view>
#include <vector>

#include "family/registry.h"
#include "texture/texture_filter.h"

namespace cgw {

// An instance of the one family machinery (family/registry.h); instance() is defined in
// registry.cpp. No filter is the reference: the truth (closed form or supersampled) is.
using TextureFilterRegistry = Registry<TextureFilterInfo>;

// One factory per filter file, named as the filter (the four mip modes share mip_filter.h).
TextureFilterInfo nearest_info();
TextureFilterInfo bilinear_info();
TextureFilterInfo nearest_mip_nearest_info();
TextureFilterInfo linear_mip_nearest_info();
TextureFilterInfo nearest_mip_linear_info();
TextureFilterInfo trilinear_info();
TextureFilterInfo ripmap_info();
TextureFilterInfo sat_info();
TextureFilterInfo aniso_info();
TextureFilterInfo ewa_info();

}  // namespace cgw
