#include "shading/shading_method.h"

namespace cgw {

ShadedFrame blank_shaded_frame(const ShadingContext& c) {
  ShadedFrame f;
  f.width = c.visible.width, f.height = c.visible.height;
  f.color.assign(c.visible.pixel_count(), c.scene.image.background);
  f.lights.assign(c.visible.pixel_count(), 0);
  return f;
}

Reflectance polygon_reflectance(const Scene& scene, const Polygon& polygon) {
  return reflectance_of(polygon.material >= 0 ? scene.materials[std::size_t(polygon.material)]
                                              : default_material(polygon.color));
}

Reflectance pixel_reflectance(const ShadingContext& c, std::size_t k, const Polygon& polygon) {
  Reflectance r = polygon_reflectance(c.scene, polygon);
  if (c.textured && (*c.textured)[k]) r.ka = r.kd = glm::dvec3((*c.texel)[k]);
  return r;
}

OptionSpec threads_option() { return {"threads", "rows in bands, one thread each (1..64)", "1", {}}; }

int threads_from(const std::string& owner, const OptionValues& values) {
  return static_cast<int>(whole_number_option(owner, values, "threads", 1, 64));
}

template <>
ShadingRegistry& ShadingRegistry::instance() {
  static ShadingRegistry registry = [] {
    ShadingRegistry r("shading method");
    // One line per method; the reference last.
    r.add(unlit_shading_info());
    r.add(flat_shading_info());
    r.add(gouraud_shading_info());
    r.add(phong_shading_info());
    r.add(exact_shading_info());
    return r;
  }();
  return registry;
}

}  // namespace cgw
