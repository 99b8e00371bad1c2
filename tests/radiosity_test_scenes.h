// Scenes for the radiosity tests, built in memory: boxes seen from inside (normals inward) and
// pairs of rectangles in the configurations of the closed forms.
#pragma once

#include <glm/glm.hpp>
#include <string>
#include <vector>

#include "scene/scene.h"

namespace cgw::test {

// A material per call; returns its index.
inline int add_material(Scene& s, const glm::dvec3& reflectance, const glm::dvec3& emission) {
  Material m;
  m.name = "m" + std::to_string(s.materials.size());
  m.ka = m.kd = reflectance;
  m.emission = emission;
  m.origin = "materials[" + std::to_string(s.materials.size()) + "]";
  s.materials.push_back(m);
  return int(s.materials.size()) - 1;
}

// The rectangle o, o + u, o + u + v, o + v: its front (normal u x v) emits and receives.
inline void add_rectangle(Scene& s, const glm::dvec3& o, const glm::dvec3& u, const glm::dvec3& v,
                          int material) {
  Polygon p;
  p.id = PolygonId(s.polygons.size() + 1);
  p.vertices = {o, o + u, o + u + v, o + v};
  p.material = material;
  p.origin = "polygons[" + std::to_string(s.polygons.size()) + "]";
  s.polygons.push_back(p);
}

// The box [0, size.x] x [0, size.y] x [0, size.z], faces inward, in the order floor (y = 0),
// ceiling, x = 0, x = max, z = 0, z = max; face k takes material materials[k].
inline Scene box_scene(const glm::dvec3& size, const std::vector<int>& materials, Scene s = {}) {
  const double x = size.x, y = size.y, z = size.z;
  s.source = "box";
  s.camera.eye = size * 0.5 + glm::dvec3(0.0, 0.0, 0.45 * z);
  s.camera.target = size * 0.5;
  s.camera.fovy_deg = 80.0;
  s.camera.near = 0.01 * z;
  s.image.width = s.image.height = 64;
  add_rectangle(s, {0, 0, 0}, {0, 0, z}, {x, 0, 0}, materials[0]);
  add_rectangle(s, {0, y, 0}, {x, 0, 0}, {0, 0, z}, materials[1]);
  add_rectangle(s, {0, 0, 0}, {0, y, 0}, {0, 0, z}, materials[2]);
  add_rectangle(s, {x, 0, 0}, {0, 0, z}, {0, y, 0}, materials[3]);
  add_rectangle(s, {0, 0, 0}, {x, 0, 0}, {0, y, 0}, materials[4]);
  add_rectangle(s, {0, 0, z}, {0, y, 0}, {x, 0, 0}, materials[5]);
  return s;
}

// Every face the same surface.
inline Scene uniform_box(const glm::dvec3& size, const glm::dvec3& reflectance,
                         const glm::dvec3& emission) {
  Scene s;
  const int m = add_material(s, reflectance, emission);
  return box_scene(size, std::vector<int>(6, m), std::move(s));
}

// A unit square on the floor facing up, and one `distance` above it facing down.
inline Scene parallel_squares(double distance) {
  Scene s;
  s.source = "parallel squares";
  const int m = add_material(s, glm::dvec3(0.5), glm::dvec3(0.0));
  add_rectangle(s, {0, 0, 0}, {0, 0, 1}, {1, 0, 0}, m);
  add_rectangle(s, {0, distance, 0}, {1, 0, 0}, {0, 0, 1}, m);
  return s;
}

// A unit square on the floor facing up and one on the wall x = 0 facing +x, sharing the edge
// from (0, 0, 0) to (0, 0, 1).
inline Scene perpendicular_squares() {
  Scene s;
  s.source = "perpendicular squares";
  const int m = add_material(s, glm::dvec3(0.5), glm::dvec3(0.0));
  add_rectangle(s, {0, 0, 0}, {0, 0, 1}, {1, 0, 0}, m);
  add_rectangle(s, {0, 0, 0}, {0, 1, 0}, {0, 0, 1}, m);
  return s;
}

}  // namespace cgw::test
