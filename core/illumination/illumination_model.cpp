#include "illumination/illumination_model.h"

#include <cmath>

#include "illumination/light_terms.h"

namespace cgw {

Lighting scene_lighting(const Scene& scene) {
  Lighting l;
  l.ambient = scene.ambient;
  l.lights = scene.lights;
  if (l.lights.empty()) {
    Light headlight;
    headlight.kind = LightKind::directional;
    headlight.direction = glm::normalize(scene.camera.target - scene.camera.eye);
    headlight.origin = "headlight";
    l.lights.push_back(headlight);
  }
  return l;
}

Reflectance reflectance_of(const Material& m) { return {m.ka, m.kd, m.ks, m.emission, m.exponent}; }

Illuminated IlluminationModel::evaluate(const SurfacePointInput& in, const Lighting& lighting,
                                        IlluminationCounts& counts) const {
  const Reflectance& m = in.reflectance;
  ++counts.evaluations;
  Illuminated out;
  out.color = m.emission + lighting.ambient * m.ka;
  const bool specular = has_specular() && (m.ks.x > 0 || m.ks.y > 0 || m.ks.z > 0);
  for (std::size_t i = 0; i < lighting.lights.size(); ++i) {
    const Light& light = lighting.lights[i];
    const LightTerm t = light_term(light, in.position);
    if (light.kind != LightKind::directional) ++counts.normalisations;
    const double diffuse = glm::dot(t.to_light, in.normal);
    if (t.factor <= 0.0 || diffuse <= 0.0) continue;  // behind the surface, or outside the cone
    double s = 1.0;
    if (lighting.shadow) {
      ++counts.shadow.queries;
      s = lighting.shadow->visible(i, {in.position, in.normal, in.polygon}, counts.shadow);
      if (s < 1.0) ++counts.shadow.occluded;
      if (s <= 0.0) continue;
    }
    ++counts.light_terms;
    ++out.lights;
    glm::dvec3 term = m.kd * diffuse;
    if (specular) {
      const double base = specular_base(t.to_light, in.normal, in.to_eye, counts);
      if (base > 0.0) {
        ++counts.pow_calls;
        term += m.ks * std::pow(base, m.exponent);
      }
    }
    out.color += s * t.factor * light.intensity * term;
  }
  return out;
}

}  // namespace cgw
