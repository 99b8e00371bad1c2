// What the world-space casters (accel/world_rays.h) share inside accel/: the record a caster
// reads per triangle, the nearest hit under the tie rule, and how a hit is filled in. The
// readable casters (world_rays.cpp) and the fast one (world_rays_fast.cpp) use these same
// pieces, so that they decide ties and fill hits in exactly one way.
#pragma once

#include <cstdint>
#include <glm/glm.hpp>
#include <vector>

#include "accel/aabb.h"
#include "accel/world_rays.h"
#include "accel/world_triangle_test.h"

namespace cgw::world_rays_detail {

// What a caster reads per triangle during a query: the corners and the polygon (80 bytes).
struct TriangleRecord {
  glm::dvec3 a{0.0}, b{0.0}, c{0.0};
  PolygonId polygon = kBackgroundId;
  std::uint32_t index = 0;  // into WorldTriangles::triangles
};

inline std::vector<TriangleRecord> records_of(const WorldTriangles& triangles) {
  std::vector<TriangleRecord> out;
  out.reserve(triangles.triangles.size());
  for (std::size_t k = 0; k < triangles.triangles.size(); ++k) {
    const WorldTriangle& t = triangles.triangles[k];
    out.push_back({t.a, t.b, t.c, t.polygon, static_cast<std::uint32_t>(k)});
  }
  return out;
}

// Each record's bounding box, for the trees' builds.
inline std::vector<Aabb> boxes_of(const std::vector<TriangleRecord>& records) {
  std::vector<Aabb> boxes;
  boxes.reserve(records.size());
  for (const TriangleRecord& r : records) {
    Aabb box;
    box.extend(r.a), box.extend(r.b), box.extend(r.c);
    boxes.push_back(box);
  }
  return boxes;
}

// The nearest hit so far, by the tie rule: smaller t, then lower polygon id, then lower index.
struct Nearest {
  bool found = false;
  TriangleHit hit;
  PolygonId polygon = kBackgroundId;
  std::uint32_t triangle = 0;

  void offer(const TriangleHit& h, PolygonId p, std::uint32_t tri) {
    if (found &&
        (h.t > hit.t || (h.t == hit.t && (p > polygon || (p == polygon && tri > triangle)))))
      return;
    found = true, hit = h, polygon = p, triangle = tri;
  }
};

// The hit filled in: point, geometric normal facing the origin, shading normal and uv
// interpolated from the polygon's vertices.
WorldHit make_hit(const WorldTriangles& triangles, const WorldRay& ray, const Nearest& nearest);

}  // namespace cgw::world_rays_detail
