// The shadow family's reference: from each point, a ray to each light through the world-space
// caster (accel/world_rays.h); the light is hidden when anything lies between. Exact for the
// polygons as they are (no map, no resolution, no bias), so every other method's error is
// counted against it. Self-intersection: the point's own polygon is excluded, and the ray starts
// `offset` (relative to the scene's size) away from the point, so that a vertex shared with a
// neighbour (gouraud asks at vertices) does not find that neighbour at t = 0.
#include <algorithm>

#include "accel/aabb.h"
#include "accel/world_rays.h"
#include "shadow/shadow_method.h"

namespace cgw {

namespace {
class PreparedRays final : public PreparedShadows {
 public:
  PreparedRays(const Scene& scene, const Lighting& lighting, const std::string& caster,
               double offset)
      : lights_(lighting.lights), caster_(make_world_caster(caster, scene)) {
    Aabb box;
    for (const Polygon& p : scene.polygons) {
      for (const glm::dvec3& v : p.vertices) box.extend(v);
    }
    const glm::dvec3 m =
        box.empty() ? glm::dvec3(1.0) : glm::max(glm::abs(box.lo), glm::abs(box.hi));
    t_min_ = offset * std::max({m.x, m.y, m.z, 1e-300});
    build.triangles = caster_->triangles().triangles.size();
  }
  // Any hit ends the ray, so the occluder is not named.
  ShadowAnswer query(std::size_t light, const ShadowSample& s,
                     ShadowCounts& counts) const override {
    const TowardLight to = toward_light(lights_[light], s.position);
    const WorldRay ray{s.position, to.direction, t_min_, to.distance, s.polygon};
    WorldRayCounts rc;
    const bool hidden = caster_->occluded(ray, rc);
    counts.rays += rc.rays, counts.triangle_tests += rc.triangle_tests,
        counts.nodes_visited += rc.nodes_visited;
    return {hidden ? 0.0 : 1.0, kBackgroundId};
  }

 private:
  std::vector<Light> lights_;
  std::unique_ptr<WorldRayCaster> caster_;
  double t_min_ = 0.0;
};

class ShadowRays final : public ShadowMethod {
 public:
  ShadowRays(std::string caster, double offset) : caster_(std::move(caster)), offset_(offset) {}
  std::unique_ptr<PreparedShadows> prepare(const Scene& scene, const ScreenScene&,
                                           const Lighting& lighting) const override {
    return std::make_unique<PreparedRays>(scene, lighting, caster_, offset_);
  }

 private:
  std::string caster_;
  double offset_;
};
}  // namespace

ShadowInfo shadow_rays_info() {
  ShadowInfo info;
  info.name = "shadow-rays";
  info.summary = "the reference: a ray from each point to each light (world-space ray casting)";
  info.is_reference = true;
  info.options = {
      {"caster",
       "bvh-fast: a 4-wide BVH walked in float, hits decided in double (the same shadows); "
       "kdtree: the readable kd-tree over the scene's triangles; brute-force: every triangle "
       "per ray",
       "bvh-fast",
       {"bvh-fast", "kdtree", "brute-force"}},
      {"offset",
       "where the ray starts, as a fraction of the scene's largest coordinate (0..1e-3)",
       "1e-9",
       {}}};
  info.create = [](const OptionValues& o) {
    return std::make_unique<ShadowRays>(o.at("caster"),
                                        number_option("shadow-rays", o, "offset", 0.0, 1e-3));
  };
  return info;
}

}  // namespace cgw
