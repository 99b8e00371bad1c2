#include "visibility/registry.h"

#include <stdexcept>

#include "pipeline/backface_cull.h"

namespace cgw {

VisibilityRegistry::VisibilityRegistry() {
  // One line per algorithm. The reference comes first.
  add(raycast_info());
  add(raycast_kdtree_info());
  add(zbuffer_info());
  add(scanline_zbuffer_info());
  add(scanline_info());
  add(painter_info());
  add(warnock_info());
}

VisibilityRegistry& VisibilityRegistry::instance() {
  static VisibilityRegistry registry;
  return registry;
}

const OptionSpec& cull_option() {
  static const OptionSpec spec{"cull",
                               "drop polygons before the algorithm runs: none, or stages joined "
                               "by '+': back (back faces, by their signed area on screen); "
                               "frustum (whole objects whose box is outside the view frustum, "
                               "before clipping); region-pvs (the camera cell's precomputed "
                               "visible set) or point-pvs (a visible set found for this "
                               "viewpoint by occlusion tests)",
                               "none", all_cull_mode_names()};
  return spec;
}

void VisibilityRegistry::add(VisibilityAlgorithmInfo info) {
  if (find(info.name) != nullptr) {
    throw std::logic_error("visibility algorithm registered twice: " + info.name);
  }
  info.options.push_back(cull_option());  // every algorithm can be culled the same way
  algorithms_.push_back(std::move(info));
}

const VisibilityAlgorithmInfo* VisibilityRegistry::find(std::string_view name) const {
  for (const VisibilityAlgorithmInfo& info : algorithms_) {
    if (info.name == name) return &info;
  }
  return nullptr;
}

const VisibilityAlgorithmInfo& VisibilityRegistry::get(std::string_view name) const {
  if (const VisibilityAlgorithmInfo* info = find(name)) return *info;
  throw UsageError("unknown visibility algorithm '" + std::string(name) +
                   "'; valid: " + join(names(), ", "));
}

const VisibilityAlgorithmInfo& VisibilityRegistry::reference() const {
  for (const VisibilityAlgorithmInfo& info : algorithms_) {
    if (info.is_reference) return info;
  }
  throw std::logic_error("no reference visibility algorithm registered");
}

std::vector<std::string> VisibilityRegistry::names() const {
  std::vector<std::string> out;
  for (const VisibilityAlgorithmInfo& info : algorithms_) out.push_back(info.name);
  return out;
}

}  // namespace cgw
