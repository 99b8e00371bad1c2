#include "raytrace/raytrace_method.h"

namespace cgw {

RaytraceInfo none_raytrace_info() {
  RaytraceInfo info;
  info.name = "none";
  info.summary = "no rays beyond visibility: the shading stage colours the frame";
  info.create = [](const OptionValues&) { return RaytraceSettings{}; };
  return info;
}

}  // namespace cgw
