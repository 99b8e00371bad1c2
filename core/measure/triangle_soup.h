// Generated scenes for scale benchmarks: N random triangles in front of a perspective camera,
// sized so that either the depth complexity or the area per triangle is what was asked for.
#pragma once

#include <cstdint>
#include <string>

#include "scene/scene.h"

namespace cgw {

struct TriangleSoupSpec {
  std::size_t triangles = 1000;
  int width = 1024;
  int height = 768;
  // Exactly one of the two is > 0: the mean number of triangles over a pixel, or the mean area
  // of one triangle on screen in pixels.
  double depth_complexity = 10.0;
  double pixels_per_triangle = 0.0;
  std::uint32_t seed = 1;
};

Scene make_triangle_soup(const TriangleSoupSpec& spec);

// "soup-N-dc10" or "soup-N-px300": the name the bench reports the scene under.
std::string triangle_soup_name(const TriangleSoupSpec& spec);

}  // namespace cgw
