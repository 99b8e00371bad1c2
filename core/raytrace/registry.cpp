#include "raytrace/raytrace_method.h"

namespace cgw {

template <>
RaytraceRegistry& RaytraceRegistry::instance() {
  static RaytraceRegistry registry = [] {
    RaytraceRegistry r("ray tracer");
    // One line per algorithm.
    r.add(none_raytrace_info());
    r.add(whitted_raytrace_info());
    return r;
  }();
  return registry;
}

RaytraceSettings raytrace_settings(const std::string& name, const OptionValues& options) {
  const RaytraceInfo& info = RaytraceRegistry::instance().get(name);
  return info.create(resolve_options(info.name, info.options, options));
}

}  // namespace cgw
