#include "pipeline/backface_cull.h"

#include <algorithm>

namespace cgw {

std::string_view to_string(CullMode mode) { return mode == CullMode::back ? "back" : "none"; }

std::optional<CullMode> cull_mode_from_string(std::string_view name) {
  if (name == "none") return CullMode::none;
  if (name == "back") return CullMode::back;
  return std::nullopt;
}

std::size_t cull_back_faces(ScreenScene& scene) {
  const auto before = scene.polygons.size();
  std::erase_if(scene.polygons, [](const ScreenPolygon& p) { return !is_front_facing(p); });
  return before - scene.polygons.size();
}

}  // namespace cgw
