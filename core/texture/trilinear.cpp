// trilinear: bilinear lookups in the two levels around the level of detail, blended by its fraction
// (course ch. 8, "Mipmapping"; texture/mip_filter.h).
#include "texture/mip_filter.h"
#include "texture/registry.h"

namespace cgw {

TextureFilterInfo trilinear_info() {
  return mip_filter_info("trilinear", "bilinear in two levels, blended (LINEAR_MIPMAP_LINEAR)",
                         MipMode::trilinear);
}

}  // namespace cgw
