#include "visibility/registry.h"

#include <stdexcept>

#include "pipeline/backface_cull.h"

namespace cgw {

template <>
VisibilityRegistry& VisibilityRegistry::instance() {
  static VisibilityRegistry registry = [] {
    // Culling is a stage of its own, ahead of every algorithm (frame/cull_stage.h).
    VisibilityRegistry r("visibility algorithm");
    // One line per algorithm. The reference comes first.
    r.add(raycast_info());
    r.add(raycast_kdtree_info());
    r.add(zbuffer_info());
    r.add(scanline_zbuffer_info());
    r.add(scanline_info());
    r.add(painter_info());
    r.add(warnock_info());
    return r;
  }();
  return registry;
}

Choice parse_visibility_choice(const std::string& text, std::string& cull) {
  Choice choice = parse_choice_text(text);
  cull = take_cull_stage(choice.options);
  const VisibilityAlgorithmInfo& info = VisibilityRegistry::instance().get(choice.name);
  resolve_options(info.name, info.options, choice.options);  // validates names and values
  return choice;
}

}  // namespace cgw
