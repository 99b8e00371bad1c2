#include "visibility/registry.h"

#include <stdexcept>

#include "pipeline/backface_cull.h"

namespace cgw {

template <>
VisibilityRegistry& VisibilityRegistry::instance() {
  static VisibilityRegistry registry = [] {
    // Every algorithm can be culled the same way.
    VisibilityRegistry r("visibility algorithm", [](VisibilityAlgorithmInfo& info) {
      info.options.push_back(cull_option());
    });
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

}  // namespace cgw
