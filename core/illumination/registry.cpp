#include "illumination/illumination_model.h"

namespace cgw {

template <>
IlluminationRegistry& IlluminationRegistry::instance() {
  static IlluminationRegistry registry = [] {
    IlluminationRegistry r("illumination model");
    // One line per model.
    r.add(lambert_illumination_info());
    r.add(phong_illumination_info());
    r.add(blinn_illumination_info());
    return r;
  }();
  return registry;
}

}  // namespace cgw
