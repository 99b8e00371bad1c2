#include "peers/embree_peer.h"

#ifdef CGW_HAVE_EMBREE
#include <embree3/rtcore.h>
#endif

#include <algorithm>
#include <chrono>
#include <limits>
#include <stdexcept>

#include "common/bands.h"
#include "geometry/triangulate.h"
#include "pipeline/ray_depth.h"

namespace cgw::peers {

#ifndef CGW_HAVE_EMBREE
bool embree_available() { return false; }
std::optional<EmbreeCast> embree_cast(const Scene&, int, int, int) { return std::nullopt; }
#else
namespace {

double ms_since(std::chrono::steady_clock::time_point start) {
  return std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start)
      .count();
}

// Owns the device and the scene; Embree's handles are reference counted C objects.
class EmbreeScene {
 public:
  explicit EmbreeScene(const Scene& scene) {
    device_ = rtcNewDevice(nullptr);
    if (device_ == nullptr) throw std::runtime_error("Embree: rtcNewDevice failed");
    scene_ = rtcNewScene(device_);
    std::vector<float> positions;
    std::vector<unsigned> indices;
    for (const Polygon& poly : scene.polygons) {
      const auto base = static_cast<unsigned>(positions.size() / 3);
      for (const glm::dvec3& v : poly.vertices) {
        const glm::dvec3 rel = v - scene.camera.eye;
        positions.insert(positions.end(), {static_cast<float>(rel.x), static_cast<float>(rel.y),
                                           static_cast<float>(rel.z)});
      }
      for (const Triangle& t : triangulate_polygon(poly.vertices)) {
        for (std::size_t c : t) indices.push_back(base + static_cast<unsigned>(c));
        triangle_ids_.push_back(poly.id);
      }
    }
    RTCGeometry g = rtcNewGeometry(device_, RTC_GEOMETRY_TYPE_TRIANGLE);
    auto* v = static_cast<float*>(rtcSetNewGeometryBuffer(
        g, RTC_BUFFER_TYPE_VERTEX, 0, RTC_FORMAT_FLOAT3, 3 * sizeof(float), positions.size() / 3));
    auto* i = static_cast<unsigned*>(rtcSetNewGeometryBuffer(
        g, RTC_BUFFER_TYPE_INDEX, 0, RTC_FORMAT_UINT3, 3 * sizeof(unsigned), indices.size() / 3));
    std::copy(positions.begin(), positions.end(), v);
    std::copy(indices.begin(), indices.end(), i);
    rtcCommitGeometry(g);
    rtcAttachGeometry(scene_, g);
    rtcReleaseGeometry(g);
  }
  ~EmbreeScene() {
    rtcReleaseScene(scene_);
    rtcReleaseDevice(device_);
  }
  EmbreeScene(const EmbreeScene&) = delete;
  EmbreeScene& operator=(const EmbreeScene&) = delete;

  void commit() { rtcCommitScene(scene_); }
  RTCScene scene() const { return scene_; }
  PolygonId id_of(unsigned triangle) const { return triangle_ids_[triangle]; }

 private:
  RTCDevice device_ = nullptr;
  RTCScene scene_ = nullptr;
  std::vector<PolygonId> triangle_ids_;
};

}  // namespace

bool embree_available() { return true; }

std::optional<EmbreeCast> embree_cast(const Scene& scene, int width, int height, int threads) {
  EmbreeCast out;
  EmbreeScene embree(scene);
  auto start = std::chrono::steady_clock::now();
  embree.commit();
  out.build_ms = ms_since(start);

  const ViewTransform vt = make_view_transform(scene.camera, width, height);
  const glm::dmat3 to_world = glm::transpose(glm::dmat3(vt.view));
  out.ids.assign(static_cast<std::size_t>(width) * static_cast<std::size_t>(height), kBackgroundId);
  auto trace_rows = [&](int lo, int hi) {
    RTCIntersectContext context;
    rtcInitIntersectContext(&context);
    for (int j = lo; j < hi; ++j) {
      for (int i = 0; i < width; ++i) {
        const EyeRay eye = sample_ray(vt, i, j);
        const glm::dvec3 o = to_world * eye.origin, d = to_world * eye.direction;
        RTCRayHit rh{};
        rh.ray.org_x = static_cast<float>(o.x), rh.ray.org_y = static_cast<float>(o.y),
        rh.ray.org_z = static_cast<float>(o.z);
        rh.ray.dir_x = static_cast<float>(d.x), rh.ray.dir_y = static_cast<float>(d.y),
        rh.ray.dir_z = static_cast<float>(d.z);
        // The eye ray's parameter is eye-space depth, so near and far clip it as the view volume
        // does.
        rh.ray.tnear = static_cast<float>(scene.camera.near);
        rh.ray.tfar = static_cast<float>(scene.camera.far);
        rh.ray.mask = std::numeric_limits<unsigned>::max();
        rh.hit.geomID = RTC_INVALID_GEOMETRY_ID;
        rtcIntersect1(embree.scene(), &context, &rh);
        if (rh.hit.geomID != RTC_INVALID_GEOMETRY_ID) {
          out.ids[static_cast<std::size_t>(j) * static_cast<std::size_t>(width) +
                  static_cast<std::size_t>(i)] = embree.id_of(rh.hit.primID);
        }
      }
    }
  };
  start = std::chrono::steady_clock::now();
  run_in_bands(height, threads, [&](int, int lo, int hi) { trace_rows(lo, hi); });
  out.trace_ms = ms_since(start);
  return out;
}
#endif

}  // namespace cgw::peers
