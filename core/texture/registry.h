// The texture-filtering family's registry. The CLI, the bench, the GUI and the tests iterate it;
// none of them lists filters by hand. One line per filter in registry.cpp.
#pragma once

#include <string>
#include <string_view>
#include <vector>

#include "texture/texture_filter.h"

namespace cgw {

class TextureFilterRegistry {
 public:
  static TextureFilterRegistry& instance();

  void add(TextureFilterInfo info);
  const std::vector<TextureFilterInfo>& all() const { return filters_; }
  const TextureFilterInfo* find(std::string_view name) const;
  // Throws UsageError naming the valid filters.
  const TextureFilterInfo& get(std::string_view name) const;
  std::vector<std::string> names() const;

 private:
  TextureFilterRegistry();
  std::vector<TextureFilterInfo> filters_;
};

// One factory per filter file (the four mip modes share mipmap.cpp).
TextureFilterInfo nearest_info();
TextureFilterInfo bilinear_info();
TextureFilterInfo nearest_mip_nearest_info();
TextureFilterInfo linear_mip_nearest_info();
TextureFilterInfo nearest_mip_linear_info();
TextureFilterInfo trilinear_info();
TextureFilterInfo ripmap_info();
TextureFilterInfo summed_area_table_info();
TextureFilterInfo anisotropic_info();
TextureFilterInfo ewa_info();

}  // namespace cgw
