#include "scene/scene.h"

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

}  // namespace cgw
