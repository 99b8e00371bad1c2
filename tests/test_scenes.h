// Small scenes built in code for tests: an orthographic camera that maps world x, y one to one
// onto window pixels (window y = height - world y), so vertex positions are pixel positions.
#pragma once

#include <vector>

#include "scene/scene.h"

namespace cgw::test {

inline Scene pixel_scene(int width, int height) {
  Scene s;
  s.source = "test";
  s.image.width = width;
  s.image.height = height;
  s.camera.projection = Projection::orthographic;
  s.camera.ortho_height = height;
  s.camera.eye = {width / 2.0, height / 2.0, 10.0};
  s.camera.target = {width / 2.0, height / 2.0, 0.0};
  s.camera.near = 1.0;
  s.camera.far = 100.0;
  return s;
}

// Adds a polygon given in window pixels (x right, y down) at world depth z (nearer = larger z).
inline PolygonId add_window_polygon(Scene& s, const std::vector<glm::dvec2>& window, double z = 0.0) {
  Polygon p;
  p.id = static_cast<PolygonId>(s.polygons.size() + 1);
  for (const glm::dvec2& w : window) p.vertices.push_back({w.x, s.image.height - w.y, z});
  s.polygons.push_back(p);
  return p.id;
}

}  // namespace cgw::test
