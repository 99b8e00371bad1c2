// linear-mip-nearest: a bilinear lookup in the level nearest to the level of detail (course ch. 8,
// "Mipmapping"; texture/mip_filter.h).
#include "texture/mip_filter.h"
#include "texture/registry.h"

namespace cgw {

TextureFilterInfo linear_mip_nearest_info() {
  return mip_filter_info("linear-mip-nearest",
                         "bilinear in the nearest level (LINEAR_MIPMAP_NEAREST)",
                         MipMode::linear_mip_nearest);
}

}  // namespace cgw
