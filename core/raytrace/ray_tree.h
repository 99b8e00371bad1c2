// One pixel's tree of rays, as the ray tracer recorded it when asked (the window's ray-tree
// inspector and `pick --raytrace`): every ray cast, and every child ray the limits stopped, with
// its weight, where it went and what it added to the pixel.
#pragma once

#include <cstdint>
#include <glm/glm.hpp>
#include <string_view>
#include <vector>

#include "scene/scene.h"

namespace cgw {

enum class RayKind { primary, reflected, refracted, shadow };
std::string_view to_string(RayKind kind);

// Why a ray ended where it did.
enum class RayEnd {
  hit,           // it met a surface, whose local term (and children) it returns
  missed,        // it left the scene: the background colour
  by_weight,     // not cast: its weight fell below min-weight
  by_depth,      // not cast: it would have been deeper than max-depth
  light_seen,    // a shadow ray that reached its light
  light_hidden,  // a shadow ray stopped (or dimmed) by a surface
};
std::string_view to_string(RayEnd end);

struct RayNode {
  int parent = -1;  // index into RayTree::nodes; -1 for a primary ray
  RayKind kind = RayKind::primary;
  RayEnd end = RayEnd::hit;
  int depth = 0;  // bounces below the primary ray (a shadow ray has its surface point's depth)
  double weight = 1.0;
  glm::dvec3 origin{0.0}, direction{0.0};  // direction unit
  double t = 0.0;                          // to the hit (or to the light), 0 when missed
  PolygonId polygon = kBackgroundId;       // hit (a shadow ray: what hid the light, when known)
  int light = -1;                          // shadow rays: the light's index
  double visible = 1.0;                    // shadow rays: the S_i they gave
  // Refraction at the hit this ray's children leave from: the indices either side, and whether
  // the transmitted ray was refused by total internal reflection.
  double n1 = 1.0, n2 = 1.0;
  bool entering = false;
  bool total_internal_reflection = false;
  glm::dvec3 throughput{1.0};  // the product of the Kr/Kt (per channel) above this ray
  glm::dvec3 local{0.0};       // the local term at its hit (linear RGB)
  glm::dvec3 color{0.0};       // what it returns: local + Kr x reflected + Kt x refracted
  // What it adds to the pixel by itself: throughput x local (a miss: throughput x background).
  glm::dvec3 contribution() const { return throughput * (end == RayEnd::missed ? color : local); }
};

struct RayTree {
  int pixel_x = -1, pixel_y = -1;
  std::vector<RayNode> nodes;  // in the order cast: a parent before its children
  glm::dvec3 color{0.0};       // the pixel's
};

}  // namespace cgw
