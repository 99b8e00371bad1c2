#include "raster/depth_format.h"

#include <array>
#include <utility>

namespace cgw {
namespace {

constexpr std::array<std::pair<DepthFormat, std::string_view>, 4> kNames{{
    {DepthFormat::float32, "float32"},
    {DepthFormat::fixed24, "fixed24"},
    {DepthFormat::fixed16, "fixed16"},
    {DepthFormat::reversed, "reversed-z"},
}};

}  // namespace

std::string_view to_string(DepthFormat format) {
  for (const auto& [f, name] : kNames) {
    if (f == format) return name;
  }
  return "?";
}

std::optional<DepthFormat> depth_format_from_string(std::string_view name) {
  for (const auto& [f, n] : kNames) {
    if (n == name) return f;
  }
  return std::nullopt;
}

}  // namespace cgw
