// The shadow factor S_i of the illumination equation (illumination_model.h): how much of light i
// reaches a surface point, 0 (in shadow) to 1 (lit), fractional where a filter averages. The
// shadow family (shadow/shadow_method.h) makes one for a frame; the illumination model asks it
// only for the lights that would otherwise reach the point (L . N > 0, inside a spot's cone).
#pragma once

#include <cstdint>
#include <glm/glm.hpp>

#include "scene/scene.h"

namespace cgw {

// What a point is asked about: where it is, its unit normal (facing the eye) and the polygon it
// lies on (a planar polygon does not shadow itself).
struct ShadowSample {
  glm::dvec3 position{0.0};
  glm::dvec3 normal{0.0, 0.0, 1.0};
  PolygonId polygon = kBackgroundId;
};

// Plain counts, per thread, summed into shadow/... counters.
struct ShadowCounts {
  std::uint64_t queries = 0;         // S_i asked for
  std::uint64_t occluded = 0;        // answered S_i < 1
  std::uint64_t rays = 0;            // shadow-rays: rays cast
  std::uint64_t triangle_tests = 0;  // shadow-rays: ray/triangle tests
  std::uint64_t nodes_visited = 0;   // shadow-rays: kd-tree nodes
  std::uint64_t depth_compares = 0;  // shadow-zbuffer: map texels compared
  std::uint64_t polygon_tests = 0;   // shadow-polygons: point-in-shadow-polygon tests
  ShadowCounts& operator+=(const ShadowCounts& o) {
    queries += o.queries, occluded += o.occluded, rays += o.rays,
        triangle_tests += o.triangle_tests;
    nodes_visited += o.nodes_visited, depth_compares += o.depth_compares,
        polygon_tests += o.polygon_tests;
    return *this;
  }
};

// S_i, and the polygon that took light away (where the method knows it: the depth map's texel,
// the shadow polygon's caster; kBackgroundId where nothing did or the method does not say).
struct ShadowAnswer {
  double visible = 1.0;
  PolygonId occluder = kBackgroundId;
};

class ShadowFactor {
 public:
  virtual ~ShadowFactor() = default;
  // S_i for light `light` (an index into the frame's Lighting::lights) at `sample`. Called from
  // several threads at once: it must not change shared state.
  virtual ShadowAnswer query(std::size_t light, const ShadowSample& sample,
                             ShadowCounts& counts) const = 0;
  double visible(std::size_t light, const ShadowSample& sample, ShadowCounts& counts) const {
    return query(light, sample, counts).visible;
  }
};

}  // namespace cgw
