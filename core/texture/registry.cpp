#include "texture/registry.h"

#include <stdexcept>

namespace cgw {

TextureFilterRegistry::TextureFilterRegistry() {
  // One line per filter, roughly from cheapest to best.
  add(nearest_info());
  add(bilinear_info());
  add(nearest_mip_nearest_info());
  add(linear_mip_nearest_info());
  add(nearest_mip_linear_info());
  add(trilinear_info());
  add(ripmap_info());
  add(summed_area_table_info());
  add(anisotropic_info());
  add(ewa_info());
}

TextureFilterRegistry& TextureFilterRegistry::instance() {
  static TextureFilterRegistry registry;
  return registry;
}

void TextureFilterRegistry::add(TextureFilterInfo info) {
  if (find(info.name) != nullptr) throw std::logic_error("texture filter registered twice: " + info.name);
  filters_.push_back(std::move(info));
}

const TextureFilterInfo* TextureFilterRegistry::find(std::string_view name) const {
  for (const TextureFilterInfo& info : filters_) {
    if (info.name == name) return &info;
  }
  return nullptr;
}

const TextureFilterInfo& TextureFilterRegistry::get(std::string_view name) const {
  if (const TextureFilterInfo* info = find(name)) return *info;
  throw UsageError("unknown texture filter '" + std::string(name) + "'; valid: " + join(names(), ", "));
}

std::vector<std::string> TextureFilterRegistry::names() const {
  std::vector<std::string> out;
  for (const TextureFilterInfo& info : filters_) out.push_back(info.name);
  return out;
}

}  // namespace cgw
