// Embree 3 as the peer of the world-space casters (accel/world_rays.h), for the world-rays bench
// only: the same triangles in float, rtcIntersect1 for the nearest hit and rtcOccluded1 for a
// shadow ray, one ray per call as ours are asked. Built only when CMake finds Embree.
//
// Embree knows no polygon to exclude: a ray leaving a surface is given a small t_min instead,
// by the caller. The triangles are Embree's primitives in WorldTriangles order, so a hit's
// primitive is our triangle index.
#pragma once

#include <cstdint>
#include <memory>
#include <optional>

#include "accel/world_rays.h"

namespace cgw::peers {

struct EmbreeWorldHit {
  std::uint32_t triangle = 0;  // index into WorldTriangles::triangles
  float t = 0.0f;
};

class EmbreeWorldScene {
 public:
  virtual ~EmbreeWorldScene() = default;
  virtual double build_ms() const = 0;  // rtcCommitScene (its BVH build, on all cores)
  // The ray in float: origin, direction, t_min as tnear and t_max as tfar; `exclude` is ignored.
  virtual std::optional<EmbreeWorldHit> closest(const WorldRay& ray) const = 0;  // rtcIntersect1
  virtual bool occluded(const WorldRay& ray) const = 0;                          // rtcOccluded1
};

// nullptr when Embree was not found at build time.
std::unique_ptr<EmbreeWorldScene> make_embree_world_scene(const WorldTriangles& triangles);

}  // namespace cgw::peers
