// Phong shading (Phong 1975), the notes' normal-vector interpolation:
//   1. a normal at each vertex, as for Gouraud,
//   2. the normals interpolated across the polygon (the surface buffer's weights) and
//      renormalised at each pixel,
//   3. the illumination equation at each pixel with its own normal, point and view direction.
// A highlight inside a triangle is found; the cost is one evaluation per pixel instead of per vertex.
#include "shading/shading_method.h"

namespace cgw {

namespace {
class Phong final : public ShadingMethod {
 public:
  ShadedFrame shade(const ShadingContext& c) const override {
    ShadedFrame f = blank_shaded_frame(c);
    const SurfaceBuffer& s = *c.surface;
    for (std::size_t k = 0; k < f.color.size(); ++k) {
      const PolygonId id = c.visible.ids[k];
      if (id == kBackgroundId || id > c.scene.polygons.size()) continue;
      SurfacePointInput in;
      in.position = s.position[k];
      const double length = glm::length(s.normal[k]);
      in.normal = length > 0 ? s.normal[k] / length : s.face_normal[k];
      in.to_eye = toward_eye(c.scene.camera, in.position);
      f.counts.normalisations += 2;
      in.reflectance = pixel_reflectance(c, k, c.scene.polygons[id - 1]);
      const Illuminated lit = c.model.evaluate(in, c.lighting, f.counts);
      f.color[k] = glm::vec3(lit.color);
      f.lights[k] = std::uint32_t(lit.lights);
      ++f.pixels_lit;
    }
    return f;
  }
};
}  // namespace

ShadingInfo phong_shading_info() {
  ShadingInfo info;
  info.name = "phong";
  info.summary = "normals interpolated and renormalised; once per pixel";
  info.create = [](const OptionValues&) { return std::make_unique<Phong>(); };
  return info;
}

}  // namespace cgw
