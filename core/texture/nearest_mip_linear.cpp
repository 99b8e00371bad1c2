// nearest-mip-linear: the nearest texel of the two levels around the level of detail, blended by
// its fraction (course ch. 8, "Mipmapping"; texture/mip_filter.h).
#include "texture/mip_filter.h"
#include "texture/registry.h"

namespace cgw {

TextureFilterInfo nearest_mip_linear_info() {
  return mip_filter_info("nearest-mip-linear",
                         "nearest texel in two levels, blended (NEAREST_MIPMAP_LINEAR)",
                         MipMode::nearest_mip_linear);
}

}  // namespace cgw
