#include "frame/shadow_factors.h"

#include <cmath>

#include "illumination/light_terms.h"

namespace cgw {

ShadowFactors shadow_factors(const Scene& scene, const SurfaceBuffer& surface,
                             const VisibilityFrame& visible, const Lighting& lighting) {
  ShadowFactors out;
  out.lights = lighting.lights.size();
  out.factor.assign(visible.pixel_count() * out.lights, kLightFacesAway);
  out.occluder.assign(out.factor.size(), kBackgroundId);
  if (!lighting.shadow || surface.ids.empty()) return out;
  ShadowCounts ignored;
  for (std::size_t k = 0; k < visible.pixel_count(); ++k) {
    const PolygonId id = visible.ids[k];
    if (id == kBackgroundId || id > scene.polygons.size()) continue;
    const glm::dvec3 p = surface.position[k];
    glm::dvec3 n(surface.normal[k]);
    const double length = glm::length(n);
    n = length > 0 ? n / length : surface.face_normal(k);
    for (std::size_t i = 0; i < out.lights; ++i) {
      const LightTerm t = light_term(lighting.lights[i], p);
      if (t.factor <= 0.0 || glm::dot(t.to_light, n) <= 0.0) continue;
      const ShadowAnswer a = lighting.shadow->query(i, {p, n, id}, ignored);
      out.factor[k * out.lights + i] = float(a.visible);
      out.occluder[k * out.lights + i] = a.occluder;
    }
  }
  return out;
}

ShadowComparison compare_shadow_factors(const ShadowFactors& method, const ShadowFactors& reference,
                                        const VisibilityFrame& method_ids,
                                        const VisibilityFrame& reference_ids) {
  ShadowComparison c;
  const std::size_t pixels = method_ids.pixel_count();
  c.kind.assign(pixels, 0);
  if (method.lights != reference.lights || method.factor.size() != reference.factor.size() ||
      reference_ids.pixel_count() != pixels) {
    return c;
  }
  double sum = 0.0;
  for (std::size_t k = 0; k < pixels; ++k) {
    if (method_ids.ids[k] != reference_ids.ids[k] || method_ids.ids[k] == kBackgroundId) continue;
    for (std::size_t i = 0; i < method.lights; ++i) {
      const float s = method.at(k, i), r = reference.at(k, i);
      if (s == kLightFacesAway || r == kLightFacesAway) continue;
      ++c.compared;
      sum += std::abs(double(s) - double(r));
      if (r - s >= 0.5f) {
        const bool self =
            method.occluder.empty() || method.occluder[k * method.lights + i] == method_ids.ids[k];
        ++(self ? c.acne : c.aliasing);
        c.kind[k] |= self ? kShadowAcne : kShadowAliasing;
      } else if (s - r >= 0.5f) {
        ++c.leaks;
        c.kind[k] |= kShadowLeak;
      }
    }
    c.acne_pixels += c.kind[k] & kShadowAcne ? 1 : 0;
    c.aliasing_pixels += c.kind[k] & kShadowAliasing ? 1 : 0;
    c.leak_pixels += c.kind[k] & kShadowLeak ? 1 : 0;
  }
  c.mean_abs_difference = c.compared ? sum / double(c.compared) : 0.0;
  return c;
}

}  // namespace cgw
