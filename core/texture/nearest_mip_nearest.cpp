// nearest-mip-nearest: the nearest texel of the level nearest to the level of detail (course ch. 8,
// "Mipmapping"; texture/mip_filter.h).
#include "texture/mip_filter.h"
#include "texture/registry.h"

namespace cgw {

TextureFilterInfo nearest_mip_nearest_info() {
  return mip_filter_info("nearest-mip-nearest",
                         "nearest texel in the nearest level (NEAREST_MIPMAP_NEAREST)",
                         MipMode::nearest_mip_nearest);
}

}  // namespace cgw
