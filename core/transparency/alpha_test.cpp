#include "transparency/alpha_test.h"

#include <memory>
#include <optional>

#include "texture/filter_cache.h"
#include "texture/surface_mapping.h"

namespace cgw {

FragmentTest alpha_test_of(const Scene& scene, const ScreenScene& screen,
                           const std::vector<Texture>& textures, double cutoff,
                           const FilterChoice& filter) {
  struct Cut {
    std::optional<SurfaceMapping> mapping;
    const TextureFilter* filter = nullptr;
  };
  struct Cuts {
    FilterCache filters;
    std::vector<Cut> by_id;
  };
  auto cuts = std::make_shared<Cuts>(
      Cuts{FilterCache(scene, textures, filter), std::vector<Cut>(scene.polygons.size() + 1)});
  for (const ScreenPolygon& sp : screen.polygons) {
    const Polygon& p = scene.polygons[sp.id - 1];
    if (p.texture < 0 || p.uvs.empty() || std::size_t(p.texture) >= textures.size()) continue;
    cuts->by_id[sp.id] = {SurfaceMapping(screen.view, p, sp), &cuts->filters.for_polygon(p)};
  }
  return [cuts, cutoff](PolygonId id, int i, int j) {
    const Cut& c = cuts->by_id[id];
    if (!c.filter) return true;
    const std::optional<Footprint> footprint = c.mapping->at(i + 0.5, j + 0.5);
    if (!footprint) return true;
    SampleCounters counted;
    return double(c.filter->sample(*footprint, counted).a) >= cutoff;
  };
}

}  // namespace cgw
