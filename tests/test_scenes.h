// Small scenes built in code for tests: an orthographic camera that maps world x, y one to one
// onto window pixels (window y = height - world y), so vertex positions are pixel positions.
#pragma once

#include <glm/glm.hpp>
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
inline PolygonId add_window_polygon(Scene& s, const std::vector<glm::dvec2>& window,
                                    double z = 0.0) {
  Polygon p;
  p.id = static_cast<PolygonId>(s.polygons.size() + 1);
  for (const glm::dvec2& w : window) p.vertices.push_back({w.x, s.image.height - w.y, z});
  s.polygons.push_back(p);
  return p.id;
}

// A pixels x pixels window filled by one square that shows a size² procedural checker of
// cells² squares (texture 0) with `ratio` texels per pixel, pixel 0 starting `offset` texels in:
// an axis-aligned view whose exact filtered value has a closed form. Returns the polygon.
inline Polygon& add_checker_window(Scene& s, int pixels, int size, int cells, double ratio,
                                   double offset) {
  TextureDesc d;
  d.name = "c";
  d.procedural = ProceduralKind::checker;
  d.width = d.height = size;
  d.cells = cells;
  s.textures.push_back(d);
  add_window_polygon(s, {{0, 0}, {pixels, 0}, {pixels, pixels}, {0, pixels}});
  Polygon& p = s.polygons.back();
  const auto uv = [&](double x, double y) {
    return glm::dvec2((offset + x * ratio) / size, (offset + y * ratio) / size);
  };
  p.uvs = {uv(0, 0), uv(pixels, 0), uv(pixels, pixels), uv(0, pixels)};
  p.texture = static_cast<int>(s.textures.size()) - 1;
  return p;
}

}  // namespace cgw::test
