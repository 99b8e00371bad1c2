#include "transparency/alpha_test.h"

#include <memory>
#include <optional>

#include "texture/surface_mapping.h"
#include "texture/texel_sampling.h"

namespace cgw {

FragmentTest alpha_test_of(const Scene& scene, const ScreenScene& screen,
                           const std::vector<Texture>& textures, double cutoff) {
  struct Cut {
    std::optional<SurfaceMapping> mapping;
    const Texture* texture = nullptr;
  };
  auto cuts = std::make_shared<std::vector<Cut>>(scene.polygons.size() + 1);
  for (const ScreenPolygon& sp : screen.polygons) {
    const Polygon& p = scene.polygons[sp.id - 1];
    if (p.texture < 0 || p.uvs.empty() || std::size_t(p.texture) >= textures.size()) continue;
    (*cuts)[sp.id] = {SurfaceMapping(screen.view, p, sp), &textures[std::size_t(p.texture)]};
  }
  return [cuts, cutoff](PolygonId id, int i, int j) {
    const Cut& c = (*cuts)[id];
    if (!c.texture) return true;
    const std::optional<glm::dvec2> uv = c.mapping->uv_at(i + 0.5, j + 0.5);
    if (!uv) return true;
    FetchCount fetched;
    return double(sample_nearest(c.texture->base(), c.texture->sampling, *uv, fetched).a) >= cutoff;
  };
}

}  // namespace cgw
