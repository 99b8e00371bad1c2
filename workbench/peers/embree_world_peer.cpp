#include "peers/embree_world_peer.h"

#ifdef CGW_HAVE_EMBREE
#include <embree3/rtcore.h>
#endif

#include <algorithm>
#include <chrono>
#include <limits>
#include <stdexcept>

namespace cgw::peers {

#ifndef CGW_HAVE_EMBREE
std::unique_ptr<EmbreeWorldScene> make_embree_world_scene(const WorldTriangles&) { return nullptr; }
#else
namespace {

// Owns the device and the scene (reference-counted C handles).
class EmbreeWorld final : public EmbreeWorldScene {
 public:
  explicit EmbreeWorld(const WorldTriangles& triangles) {
    device_ = rtcNewDevice(nullptr);
    if (device_ == nullptr) throw std::runtime_error("Embree: rtcNewDevice failed");
    scene_ = rtcNewScene(device_);
    const std::size_t n = triangles.triangles.size();
    RTCGeometry g = rtcNewGeometry(device_, RTC_GEOMETRY_TYPE_TRIANGLE);
    auto* v = static_cast<float*>(rtcSetNewGeometryBuffer(
        g, RTC_BUFFER_TYPE_VERTEX, 0, RTC_FORMAT_FLOAT3, 3 * sizeof(float), 3 * n));
    auto* idx = static_cast<unsigned*>(rtcSetNewGeometryBuffer(
        g, RTC_BUFFER_TYPE_INDEX, 0, RTC_FORMAT_UINT3, 3 * sizeof(unsigned), n));
    for (std::size_t k = 0; k < n; ++k) {
      const WorldTriangle& t = triangles.triangles[k];
      const glm::dvec3 corners[3] = {t.a, t.b, t.c};
      for (std::size_t c = 0; c < 3; ++c) {
        for (int axis = 0; axis < 3; ++axis)
          v[9 * k + 3 * c + static_cast<std::size_t>(axis)] = static_cast<float>(corners[c][axis]);
        idx[3 * k + c] = static_cast<unsigned>(3 * k + c);
      }
    }
    rtcCommitGeometry(g);
    rtcAttachGeometry(scene_, g);
    rtcReleaseGeometry(g);
    const auto start = std::chrono::steady_clock::now();
    rtcCommitScene(scene_);
    build_ms_ =
        std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count();
  }
  ~EmbreeWorld() override {
    rtcReleaseScene(scene_);
    rtcReleaseDevice(device_);
  }
  EmbreeWorld(const EmbreeWorld&) = delete;
  EmbreeWorld& operator=(const EmbreeWorld&) = delete;

  double build_ms() const override { return build_ms_; }

  std::optional<EmbreeWorldHit> closest(const WorldRay& ray) const override {
    RTCIntersectContext context;
    rtcInitIntersectContext(&context);
    RTCRayHit rh{};
    set_ray(rh.ray, ray);
    rh.hit.geomID = RTC_INVALID_GEOMETRY_ID;
    rh.hit.primID = RTC_INVALID_GEOMETRY_ID;
    rtcIntersect1(scene_, &context, &rh);
    if (rh.hit.geomID == RTC_INVALID_GEOMETRY_ID) return std::nullopt;
    return EmbreeWorldHit{rh.hit.primID, rh.ray.tfar};
  }

  bool occluded(const WorldRay& ray) const override {
    RTCIntersectContext context;
    rtcInitIntersectContext(&context);
    RTCRay r{};
    set_ray(r, ray);
    rtcOccluded1(scene_, &context, &r);
    return r.tfar < 0.0f;  // Embree sets tfar to -inf when it finds a hit
  }

 private:
  static void set_ray(RTCRay& r, const WorldRay& ray) {
    r.org_x = static_cast<float>(ray.origin.x), r.org_y = static_cast<float>(ray.origin.y);
    r.org_z = static_cast<float>(ray.origin.z);
    r.dir_x = static_cast<float>(ray.direction.x), r.dir_y = static_cast<float>(ray.direction.y);
    r.dir_z = static_cast<float>(ray.direction.z);
    r.tnear = static_cast<float>(ray.t_min);
    r.tfar = static_cast<float>(ray.t_max);
    r.mask = std::numeric_limits<unsigned>::max();
    r.flags = 0;
  }

  RTCDevice device_ = nullptr;
  RTCScene scene_ = nullptr;
  double build_ms_ = 0.0;
};

}  // namespace

std::unique_ptr<EmbreeWorldScene> make_embree_world_scene(const WorldTriangles& triangles) {
  return std::make_unique<EmbreeWorld>(triangles);
}
#endif

}  // namespace cgw::peers
