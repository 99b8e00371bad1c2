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
// A transparent surface on the way to the light: what it passes (the mean of its Kt).
double passed_by(const Scene& scene, PolygonId id) {
  const Polygon& p = scene.polygons[id - 1];
  const Material m =
      p.material >= 0 ? scene.materials[std::size_t(p.material)] : default_material(p.color);
  return (m.kt.x + m.kt.y + m.kt.z) / 3.0;
}

// How many transparent surfaces a filtered shadow ray passes before it counts as blocked.
constexpr int kMaxFilteredSurfaces = 64;

class PreparedRays final : public PreparedShadows {
 public:
  PreparedRays(std::shared_ptr<const WorldRayCaster> caster, const Scene& scene,
               const Lighting& lighting, double offset, bool filtered)
      : scene_(scene), lights_(lighting.lights), caster_(std::move(caster)), filtered_(filtered) {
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
    WorldRay ray{s.position, to.direction, t_min_, to.distance, s.polygon};
    WorldRayCounts rc;
    double visible = 1.0;
    if (!filtered_) {
      visible = caster_->occluded(ray, rc) ? 0.0 : 1.0;
    } else {
      for (int passed = 0; visible > 0.0; ++passed) {
        const auto hit = caster_->closest(ray, rc);
        if (!hit) break;
        visible = passed < kMaxFilteredSurfaces ? visible * passed_by(scene_, hit->polygon) : 0.0;
        ray.origin = hit->point;
        ray.t_max -= hit->t;
        ray.exclude = hit->polygon;
      }
    }
    counts.rays += rc.rays, counts.triangle_tests += rc.triangle_tests,
        counts.nodes_visited += rc.nodes_visited;
    return {visible, kBackgroundId};
  }

 private:
  const Scene& scene_;
  std::vector<Light> lights_;
  std::shared_ptr<const WorldRayCaster> caster_;
  bool filtered_ = false;
  double t_min_ = 0.0;
};

class ShadowRays final : public ShadowMethod {
 public:
  ShadowRays(std::string caster, double offset) : caster_(std::move(caster)), offset_(offset) {}
  std::unique_ptr<PreparedShadows> prepare(const Scene& scene, const ScreenScene&,
                                           const Lighting& lighting) const override {
    return shadow_rays_through(make_world_caster(caster_, scene), scene, lighting, offset_, false);
  }

 private:
  std::string caster_;
  double offset_;
};
}  // namespace

std::unique_ptr<PreparedShadows> shadow_rays_through(std::shared_ptr<const WorldRayCaster> caster,
                                                     const Scene& scene, const Lighting& lighting,
                                                     double offset, bool filtered) {
  return std::make_unique<PreparedRays>(std::move(caster), scene, lighting, offset, filtered);
}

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
