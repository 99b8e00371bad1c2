#include "raytrace/ray_tree.h"

namespace cgw {

std::string_view to_string(RayKind kind) {
  switch (kind) {
    case RayKind::primary:
      return "primary";
    case RayKind::reflected:
      return "reflected";
    case RayKind::refracted:
      return "refracted";
    case RayKind::shadow:
      return "shadow";
  }
  return "primary";
}

std::string_view to_string(RayEnd end) {
  switch (end) {
    case RayEnd::hit:
      return "hit";
    case RayEnd::missed:
      return "missed";
    case RayEnd::by_weight:
      return "stopped by weight";
    case RayEnd::by_depth:
      return "stopped by depth";
    case RayEnd::light_seen:
      return "light reached";
    case RayEnd::light_hidden:
      return "light hidden";
  }
  return "hit";
}

}  // namespace cgw
