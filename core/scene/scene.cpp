#include "scene/scene.h"

#include <array>
#include <utility>

namespace cgw {

namespace {
constexpr std::string_view kPerspectiveName = "perspective";
constexpr std::string_view kOrthographicName = "orthographic";
}  // namespace

std::string_view to_string(Projection projection) {
  switch (projection) {
    case Projection::perspective:
      return kPerspectiveName;
    case Projection::orthographic:
      return kOrthographicName;
  }
  return kPerspectiveName;  // unreachable for valid enumerators
}

std::optional<Projection> projection_from_string(std::string_view name) {
  if (name == kPerspectiveName) return Projection::perspective;
  if (name == kOrthographicName) return Projection::orthographic;
  return std::nullopt;
}

Material default_material(const glm::vec3& color) {
  Material m;
  m.name = "default";
  m.ka = glm::dvec3(color);
  m.kd = glm::dvec3(color);
  m.ks = glm::dvec3(0.0);
  return m;
}

namespace {
template <typename Enum, std::size_t N>
std::optional<Enum> enum_from(const std::array<std::pair<Enum, std::string_view>, N>& names,
                              std::string_view name) {
  for (const auto& [value, text] : names) {
    if (text == name) return value;
  }
  return std::nullopt;
}
template <typename Enum, std::size_t N>
std::string_view enum_name(const std::array<std::pair<Enum, std::string_view>, N>& names,
                           Enum value) {
  for (const auto& [v, text] : names) {
    if (v == value) return text;
  }
  return names[0].second;
}
constexpr std::array<std::pair<LightKind, std::string_view>, 3> kLightKinds = {
    {{LightKind::point, "point"},
     {LightKind::directional, "directional"},
     {LightKind::spot, "spot"}}};
constexpr std::array<std::pair<SurfaceKind, std::string_view>, 3> kSurfaceKinds = {
    {{SurfaceKind::sphere, "sphere"},
     {SurfaceKind::cylinder, "cylinder"},
     {SurfaceKind::torus, "torus"}}};
}  // namespace

std::string_view to_string(LightKind kind) { return enum_name(kLightKinds, kind); }
std::optional<LightKind> light_kind_from_string(std::string_view name) {
  return enum_from(kLightKinds, name);
}
std::string_view to_string(SurfaceKind kind) { return enum_name(kSurfaceKinds, kind); }
std::optional<SurfaceKind> surface_kind_from_string(std::string_view name) {
  return enum_from(kSurfaceKinds, name);
}

}  // namespace cgw
