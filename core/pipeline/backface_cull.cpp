#include "pipeline/backface_cull.h"

#include <algorithm>

#include "common/options.h"

namespace cgw {

std::string to_string(CullMode mode) {
  std::string out;
  auto add = [&](bool on, const char* name) {
    if (!on) return;
    if (!out.empty()) out += '+';
    out += name;
  };
  add(mode.back, "back");
  add(mode.frustum, "frustum");
  add(mode.region_pvs, "region-pvs");
  add(mode.point_pvs, "point-pvs");
  return out.empty() ? "none" : out;
}

std::vector<std::string> all_cull_mode_names() {
  std::vector<std::string> names;
  for (int pvs = 0; pvs < 3; ++pvs) {
    for (int bits = 0; bits < 4; ++bits) {
      names.push_back(to_string({(bits & 1) != 0, (bits & 2) != 0, pvs == 1, pvs == 2}));
    }
  }
  return names;
}

std::optional<CullMode> cull_mode_from_string(std::string_view name) {
  for (int pvs = 0; pvs < 3; ++pvs) {
    for (int bits = 0; bits < 4; ++bits) {
      const CullMode mode{(bits & 1) != 0, (bits & 2) != 0, pvs == 1, pvs == 2};
      if (to_string(mode) == name) return mode;
    }
  }
  return std::nullopt;
}

std::size_t cull_back_faces(ScreenScene& scene) {
  const auto before = scene.polygons.size();
  std::erase_if(scene.polygons, [](const ScreenPolygon& p) { return !is_front_facing(p); });
  return before - scene.polygons.size();
}

std::string take_cull_stage(std::map<std::string, std::string>& options) {
  const auto it = options.find("cull");
  if (it == options.end()) return "none";
  std::string cull = checked_cull_stage(it->second);
  options.erase(it);
  return cull;
}

std::string checked_cull_stage(const std::string& text) {
  const std::optional<CullMode> mode = cull_mode_from_string(text);
  if (!mode) throw UsageError("cull '" + text + "': valid: " + join(all_cull_mode_names(), ", "));
  return to_string(*mode);
}

}  // namespace cgw
