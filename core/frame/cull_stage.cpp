#include "frame/cull_stage.h"

#include "family/choice.h"
#include "pipeline/backface_cull.h"

namespace cgw {

template <>
CullRegistry& CullRegistry::instance() {
  static CullRegistry registry = [] {
    CullRegistry r("cull stage");
    r.add({.name = "back",
           .summary =
               "back faces, by their signed area on screen (a view-direction test is wrong in "
               "perspective)"});
    r.add({.name = "frustum",
           .summary =
               "whole objects whose bounding box is outside the view frustum, before clipping"});
    r.add({.name = "region-pvs",
           .summary = "polygons outside the camera cell's precomputed potentially visible set"});
    r.add(
        {.name = "point-pvs",
         .summary = "polygons outside a visible set found for this viewpoint by occlusion tests"});
    return r;
  }();
  return registry;
}

std::string parse_cull_stage(const std::string& text) {
  if (text.empty() || text == "none") return "none";
  for (const std::string& part : split_list(text, '+')) CullRegistry::instance().get(part);
  if (!cull_mode_from_string(text)) {
    throw UsageError("cull '" + text +
                     "': stages are joined by '+' in the order back, frustum, region-pvs or "
                     "point-pvs (at most one of the two), e.g. back+frustum+point-pvs");
  }
  return text;
}

}  // namespace cgw
