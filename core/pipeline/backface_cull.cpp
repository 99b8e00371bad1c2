#include "pipeline/backface_cull.h"

#include <algorithm>

namespace cgw {

std::string to_string(CullMode mode) {
  if (mode.back && mode.frustum) return "back+frustum";
  if (mode.back) return "back";
  return mode.frustum ? "frustum" : "none";
}

std::optional<CullMode> cull_mode_from_string(std::string_view name) {
  for (const CullMode mode : {CullMode{false, false}, CullMode{true, false}, CullMode{false, true},
                              CullMode{true, true}}) {
    if (to_string(mode) == name) return mode;
  }
  return std::nullopt;
}

std::size_t cull_back_faces(ScreenScene& scene) {
  const auto before = scene.polygons.size();
  std::erase_if(scene.polygons, [](const ScreenPolygon& p) { return !is_front_facing(p); });
  return before - scene.polygons.size();
}

}  // namespace cgw
