#include "texture/registry.h"

#include <stdexcept>

namespace cgw {

template <>
TextureFilterRegistry& TextureFilterRegistry::instance() {
  static TextureFilterRegistry registry = [] {
    TextureFilterRegistry r("texture filter");
    // One line per filter, roughly from cheapest to best.
    r.add(nearest_info());
    r.add(bilinear_info());
    r.add(nearest_mip_nearest_info());
    r.add(linear_mip_nearest_info());
    r.add(nearest_mip_linear_info());
    r.add(trilinear_info());
    r.add(ripmap_info());
    r.add(sat_info());
    r.add(aniso_info());
    r.add(ewa_info());
    return r;
  }();
  return registry;
}

}  // namespace cgw
