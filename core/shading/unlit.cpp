// Unlit: each pixel takes the colour of the polygon visibility found there (or its texel), as
// every image was before lighting: what the visibility stage alone answers.
#include "shading/shading_method.h"

namespace cgw {

namespace {
class Unlit final : public ShadingMethod {
 public:
  ShadedFrame shade(const ShadingContext& c) const override {
    ShadedFrame f = blank_shaded_frame(c);
    for (std::size_t k = 0; k < f.color.size(); ++k) {
      const PolygonId id = c.visible.ids[k];
      if (id == kBackgroundId || id > c.scene.polygons.size()) continue;
      f.color[k] = c.textured && (*c.textured)[k] ? (*c.texel)[k] : c.scene.polygons[id - 1].color;
    }
    return f;
  }
};
}  // namespace

ShadingInfo unlit_shading_info() {
  ShadingInfo info;
  info.name = "unlit";
  info.summary = "no light: the polygon's colour (or texel), as visibility alone shows it";
  info.needs_surface = false;
  info.create = [](const OptionValues&) { return std::make_unique<Unlit>(); };
  return info;
}

}  // namespace cgw
