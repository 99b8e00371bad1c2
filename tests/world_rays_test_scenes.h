// What the world-space ray tests build their scenes and rays from.
#pragma once

#include <glm/glm.hpp>
#include <random>
#include <vector>

#include "scene/scene.h"

namespace cgw::test {

// Appends a polygon with the next id and returns the id.
inline PolygonId add_polygon(Scene& s, std::vector<glm::dvec3> vertices) {
  Polygon p;
  p.id = static_cast<PolygonId>(s.polygons.size() + 1);
  p.vertices = std::move(vertices);
  s.polygons.push_back(std::move(p));
  return s.polygons.back().id;
}

// A direction uniform on the sphere (not normalised).
inline glm::dvec3 random_direction(std::mt19937& rng) {
  std::normal_distribution<double> g(0.0, 1.0);
  for (;;) {
    const glm::dvec3 d{g(rng), g(rng), g(rng)};
    if (glm::length(d) > 1e-6) return d;
  }
}

}  // namespace cgw::test
