#include "texture/filter_cache.h"

#include "scene/scene_loader.h"
#include "texture/registry.h"

namespace cgw {

const TextureFilter& FilterCache::for_polygon(const Polygon& p) {
  std::string name = choice_.filter;
  OptionValues given = choice_.options;
  if (name.empty()) {
    name = p.texture_filter.empty() ? choice_.fallback : p.texture_filter;
    given.clear();
    if (TextureFilterRegistry::instance().find(name) == nullptr) {
      throw SceneError(scene_.source,
                       (p.texture_origin.empty() ? p.origin : p.texture_origin) + ".filter",
                       "unknown texture filter '" + name +
                           "'; valid: " + join(TextureFilterRegistry::instance().names(), ", "));
    }
  }
  auto& slot = filters_[{p.texture, name}];
  if (!slot) {
    const TextureFilterInfo& info = TextureFilterRegistry::instance().get(name);
    slot = info.create(resolve_options(info.name, info.options, given),
                       textures_[static_cast<std::size_t>(p.texture)]);
    memory_ += slot->memory_bytes();
  }
  return *slot;
}

}  // namespace cgw
