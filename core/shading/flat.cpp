// Flat (constant) shading, the notes' first method: the illumination equation once per polygon,
// at its centroid with its plane normal, and that colour everywhere on it. Cheap, and right for
// a polygon that really is flat under a distant light and a distant eye; on a tessellated curved
// surface it shows every facet, and Mach bands exaggerate the steps between them.
#include <unordered_map>

#include "shading/shading_method.h"

namespace cgw {

namespace {
class Flat final : public ShadingMethod {
 public:
  ShadedFrame shade(const ShadingContext& c) const override {
    ShadedFrame f = blank_shaded_frame(c);
    std::unordered_map<PolygonId, Illuminated> lit;  // by id, evaluated when first seen
    for (std::size_t k = 0; k < f.color.size(); ++k) {
      const PolygonId id = c.visible.ids[k];
      if (id == kBackgroundId || id > c.scene.polygons.size()) continue;
      auto it = lit.find(id);
      if (it == lit.end()) {
        const Polygon& p = c.scene.polygons[id - 1];
        const PolygonGeometry& g = c.surface->geometry[id];
        SurfacePointInput in;
        in.position = g.centroid;
        in.normal = facing_sign(c.scene.camera, p, g.plane_normal) * g.plane_normal;
        in.to_eye = toward_eye(c.scene.camera, g.centroid);
        in.reflectance = polygon_reflectance(c.scene, p);
        it = lit.emplace(id, c.model.evaluate(in, c.lighting, f.counts)).first;
        ++f.polygons_lit;
      }
      f.color[k] = glm::vec3(it->second.color);
      f.lights[k] = std::uint32_t(it->second.lights);
      if (c.textured && (*c.textured)[k]) f.color[k] *= (*c.texel)[k];  // GL_MODULATE
    }
    return f;
  }
};
}  // namespace

ShadingInfo flat_shading_info() {
  ShadingInfo info;
  info.name = "flat";
  info.summary = "once per polygon, at its centroid with its plane normal";
  info.create = [](const OptionValues&) { return std::make_unique<Flat>(); };
  return info;
}

}  // namespace cgw
