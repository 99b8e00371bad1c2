#include <chrono>
#include <cmath>
#include <limits>

#include "shadow/shadow_method.h"

namespace cgw {

template <>
ShadowRegistry& ShadowRegistry::instance() {
  static ShadowRegistry registry = [] {
    ShadowRegistry r("shadow method");
    // One line per method; the reference last.
    r.add(none_shadow_info());
    r.add(shadow_zbuffer_info());
    r.add(shadow_polygons_info());
    r.add(shadow_rays_info());
    return r;
  }();
  return registry;
}

std::unique_ptr<PreparedShadows> prepare_shadows(const Scene& scene, const ScreenScene& screen,
                                                 const Lighting& lighting, const std::string& name,
                                                 const OptionValues& options) {
  const ShadowInfo& info = ShadowRegistry::instance().get(name);
  const auto method = info.create(resolve_options(info.name, info.options, options));
  const auto t0 = std::chrono::steady_clock::now();
  std::unique_ptr<PreparedShadows> prepared = method->prepare(scene, screen, lighting);
  if (prepared) {
    prepared->build.build_ms =
        std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count();
  }
  return prepared;
}

TowardLight toward_light(const Light& light, const glm::dvec3& point) {
  if (light.kind == LightKind::directional) {
    return {-glm::normalize(light.direction), std::numeric_limits<double>::infinity()};
  }
  const glm::dvec3 d = light.position - point;
  const double distance = glm::length(d);
  return {distance > 0.0 ? d / distance : glm::dvec3(0.0, 1.0, 0.0), distance};
}

}  // namespace cgw
