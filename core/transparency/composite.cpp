#include "transparency/composite.h"

#include <algorithm>

namespace cgw {

glm::dvec3 transmission_of(const Scene& scene, PolygonId id) {
  if (id == kBackgroundId || id > scene.polygons.size()) return glm::dvec3(0.0);
  const Polygon& p = scene.polygons[id - 1];
  return p.material >= 0 ? scene.materials[std::size_t(p.material)].kt : glm::dvec3(0.0);
}

glm::dvec3 filter_colour_of(const Scene& scene, PolygonId id) {
  if (id == kBackgroundId || id > scene.polygons.size()) return glm::dvec3(1.0);
  const Polygon& p = scene.polygons[id - 1];
  return p.material >= 0 ? scene.materials[std::size_t(p.material)].kd : glm::dvec3(p.color);
}

bool is_opaque(const Scene& scene, PolygonId id) {
  const glm::dvec3 kt = transmission_of(scene, id);
  return kt.x <= 0.0 && kt.y <= 0.0 && kt.z <= 0.0;
}

bool has_transparent_polygons(const Scene& scene) {
  return std::any_of(scene.polygons.begin(), scene.polygons.end(),
                     [&](const Polygon& p) { return !is_opaque(scene, p.id); });
}

std::vector<glm::vec3> composite_layers(const Scene& scene, const Layers& layers,
                                        const std::vector<const std::vector<glm::vec3>*>& colours,
                                        const TransparencyBlend* blend, bool clamp_each) {
  const std::size_t n = layers.per_pixel.size();
  std::vector<glm::vec3> out(n, scene.image.background);
  for (std::size_t k = 0; k < n; ++k) {
    glm::dvec3 c(scene.image.background);
    for (std::size_t l = layers.per_pixel[k]; l-- > 0;) {
      const PolygonId id = layers.frames[l].ids[k];
      glm::dvec3 own((*colours[l])[k]);
      if (clamp_each) own = glm::clamp(own, 0.0, 1.0);
      c = !blend || is_opaque(scene, id)
              ? own
              : blend->over(own, transmission_of(scene, id), filter_colour_of(scene, id), c);
      if (clamp_each) c = glm::clamp(c, 0.0, 1.0);
    }
    out[k] = glm::vec3(c);
  }
  return out;
}

}  // namespace cgw
