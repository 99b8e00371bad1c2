// The four mip-map modes of OpenGL (course ch. 8, "Mipmapping"): the level of detail from the
// footprint picks one level (nearest mip) or blends the two around it (linear mip, trilinear
// when the texels are bilinear too). Each is a filter file of its own; they share one class.
#pragma once

#include <string>

#include "texture/mip_sampling.h"
#include "texture/texture_filter.h"

namespace cgw {

// The registry entry of one mode: its options (the level build, the LOD, lod-log2 and
// mag-switch) and its factory.
TextureFilterInfo mip_filter_info(std::string name, std::string summary, MipMode mode);

}  // namespace cgw
