// The texture filters a frame samples with: one instance per (texture, filter name), so that mip
// levels and tables are built once. The choice's filter, or each polygon's scene choice (its
// "filter", else the choice's fallback) when the choice names none. Shared by the texturing
// stage and the alpha test, so that both read a polygon's texture through the same filter.
#pragma once

#include <map>
#include <memory>
#include <string>
#include <utility>
#include <vector>

#include "scene/scene.h"
#include "texture/textured_render.h"

namespace cgw {

class FilterCache {
 public:
  // The scene and the textures must outlive the cache; the choice is copied.
  FilterCache(const Scene& scene, const std::vector<Texture>& textures, FilterChoice choice)
      : scene_(scene), textures_(textures), choice_(std::move(choice)) {}

  // Throws SceneError naming the polygon when its scene choice is not a registered filter.
  const TextureFilter& for_polygon(const Polygon& p);
  std::size_t memory() const { return memory_; }

 private:
  const Scene& scene_;
  const std::vector<Texture>& textures_;
  FilterChoice choice_;
  std::map<std::pair<int, std::string>, std::unique_ptr<TextureFilter>> filters_;
  std::size_t memory_ = 0;
};

}  // namespace cgw
