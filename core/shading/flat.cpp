// Flat (constant) shading, the notes' first method: the illumination equation once per polygon,
// at its centroid with its plane normal, and that colour everywhere on it. Cheap, and right for
// a polygon that really is flat under a distant light and a distant eye; on a tessellated curved
// surface it shows every facet, and Mach bands exaggerate the steps between them. It needs no
// surface buffer: only which polygon each pixel sees.
#include "shading/shading_method.h"

namespace cgw {

namespace {
class Flat final : public ShadingMethod {
 public:
  ShadedFrame shade(const ShadingContext& c) const override {
    ShadedFrame f = blank_shaded_frame(c);
    // 1. Once per polygon seen.
    std::vector<std::optional<Illuminated>> lit(c.scene.polygons.size() + 1);
    for (PolygonId id : c.visible.ids) {
      if (id == kBackgroundId || id > c.scene.polygons.size() || lit[id]) continue;
      const Polygon& p = c.scene.polygons[id - 1];
      const PolygonGeometry g = polygon_geometry(p, c.scene.camera);
      SurfacePointInput in;
      in.position = g.centroid;
      in.normal = g.facing_normal();
      in.to_eye = toward_eye(c.scene.camera, g.centroid);
      in.reflectance = polygon_reflectance(c.scene, p);
      in.polygon = id;
      lit[id] = c.model.evaluate(in, c.lighting, f.counts);
      ++f.polygons_lit;
    }
    // 2. Its colour everywhere on it.
    for (std::size_t k = 0; k < f.color.size(); ++k) {
      const PolygonId id = c.visible.ids[k];
      if (id == kBackgroundId || id > c.scene.polygons.size()) continue;
      f.color[k] = glm::vec3(lit[id]->color);
      f.lights[k] = std::uint32_t(lit[id]->lights);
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
  info.needs_surface = false;
  info.create = [](const OptionValues&) { return std::make_unique<Flat>(); };
  return info;
}

}  // namespace cgw
