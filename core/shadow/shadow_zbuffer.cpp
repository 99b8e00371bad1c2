// The shadow z-buffer (Williams 1978), the notes' two-pass method:
//   1. from each light, the scene drawn by a visibility algorithm (any registered one: they all
//      give the same ids) into a depth map of resolution x resolution texels, one per light view
//      (shadow/light_views.h: a cube of six for a point light). A texel keeps the depth, along the
//      view's axis, of the polygon its centre sees, from that polygon's plane;
//   2. a point is lit by the light when it is not farther than the map says, less a bias:
//        lit  <=>  d(point) - bias - slope_bias * texel * tan(theta)  <=  d(texel)
//      where texel is one texel's size in the world at the point's depth and theta the angle
//      between the normal and the light. Without the bias a surface shadows itself wherever the
//      map's texel centre lies in front of the point (acne); too much, and shadows come loose
//      from their casters (peter-panning, light leaking under a thin wall).
//   pcf=N: percentage-closer filtering, the comparison at N x N texels around the point averaged
//   (soft edges, a fractional S_i). depth-format: how the map stores depth (float32: the eye
//   depth as a float; fixed24, fixed16: the window depth in 2^24 or 2^16 steps, as a GL depth
//   texture does, coarse far from the light).
#include <algorithm>
#include <cmath>
#include <limits>

#include "shadow/light_views.h"
#include "shadow/shadow_method.h"
#include "visibility/run.h"

namespace cgw {

namespace {
enum class DepthFormat { float32, fixed24, fixed16 };

struct DepthMap {
  std::string label;
  ViewTransform view;
  std::vector<float> depth;    // eye depth along the view's axis; infinity where nothing is seen
  std::vector<PolygonId> ids;  // the polygon each texel sees
  std::size_t index(int i, int j) const {
    return std::size_t(j) * std::size_t(view.width) + std::size_t(i);
  }
};

double stored(const ViewTransform& vt, double eye_depth, DepthFormat format) {
  if (format == DepthFormat::float32) return double(float(eye_depth));
  const double steps = format == DepthFormat::fixed24 ? 16777215.0 : 65535.0;
  const double z = std::clamp(eye_depth_to_window(vt, eye_depth), 0.0, 1.0);
  return window_to_eye_depth(vt, std::round(z * steps) / steps);
}

DepthMap draw_depth_map(const Scene& scene, const Camera& camera, int resolution,
                        const VisibilityAlgorithmInfo& algorithm, DepthFormat format,
                        ShadowBuild& build) {
  Scene from_light = scene;
  from_light.camera = camera;
  const ScreenScene screen = build_screen_scene(from_light, resolution, resolution);
  const VisibilityRun run = run_visibility(algorithm, {}, screen, 1);
  std::vector<const ScreenPolygon*> by_id(scene.polygons.size() + 1, nullptr);
  for (const ScreenPolygon& p : screen.polygons) by_id[p.id] = &p;
  DepthMap map{"", screen.view,
               std::vector<float>(std::size_t(resolution) * std::size_t(resolution),
                                  std::numeric_limits<float>::infinity()),
               run.frame.ids};
  for (int j = 0; j < resolution; ++j) {
    for (int i = 0; i < resolution; ++i) {
      const std::size_t k = run.frame.index(i, j);
      const PolygonId id = run.frame.ids[k];
      if (id == kBackgroundId || id >= by_id.size() || by_id[id] == nullptr) continue;
      // The texel centre's ray meets the polygon's plane: dot(n, o + s d) = offset.
      const ScreenPolygon& p = *by_id[id];
      const EyeRay ray = eye_ray_through(map.view, i + 0.5, j + 0.5);
      const double denominator = glm::dot(p.eye_normal, ray.direction);
      if (denominator == 0.0) continue;  // edge-on: no depth of its own
      const double s = (p.eye_offset - glm::dot(p.eye_normal, ray.origin)) / denominator;
      map.depth[k] = float(stored(map.view, s, format));
      ++build.texels_written;
    }
  }
  ++build.maps;
  return map;
}

class PreparedMaps final : public PreparedShadows {
 public:
  struct Settings {
    int resolution = 512;
    double bias = 0.0, slope_bias = 0.0;
    int pcf = 1;
    DepthFormat format = DepthFormat::float32;
    const VisibilityAlgorithmInfo* visibility = nullptr;
  };
  PreparedMaps(const Scene& scene, const Lighting& lighting, const Settings& settings)
      : lights_(lighting.lights), settings_(settings) {
    for (const Light& light : lights_) {
      std::vector<DepthMap> maps;
      for (const LightView& v : light_views(scene, light)) {
        maps.push_back(draw_depth_map(scene, v.camera, settings.resolution, *settings.visibility,
                                      settings.format, build));
        maps.back().label = v.label;
      }
      maps_.push_back(std::move(maps));
    }
  }

  // The occluder: the polygon of the first texel that failed, the centre's first.
  ShadowAnswer query(std::size_t light, const ShadowSample& s,
                     ShadowCounts& counts) const override {
    const Light& l = lights_[light];
    const DepthMap& map = maps_[light][light_view_of(l, s.position)];
    const glm::dvec4 eye = map.view.view * glm::dvec4(s.position, 1.0);
    const double depth = -eye.z;
    const glm::dvec3 w = clip_to_window(map.view, map.view.projection * eye);
    const int n = map.view.width;
    // The bias at this point: constant, and in texels along the slope the light sees.
    const double texel = map.view.camera.projection == Projection::perspective
                             ? 2.0 * map.view.half_height * depth / n
                             : map.view.camera.ortho_height / n;
    const double cos_theta =
        std::clamp(std::abs(glm::dot(s.normal, toward_light(l, s.position).direction)), 1e-9, 1.0);
    const double tan_theta = std::min(std::sqrt(1.0 - cos_theta * cos_theta) / cos_theta, 20.0);
    const double limit = depth - settings_.bias - settings_.slope_bias * texel * tan_theta;
    const int ci = std::clamp(int(std::floor(w.x)), 0, n - 1),
              cj = std::clamp(int(std::floor(w.y)), 0, n - 1);
    const int r = settings_.pcf / 2;
    int lit = 0, compared = 0;
    ShadowAnswer answer;
    if (limit > double(map.depth[map.index(ci, cj)])) answer.occluder = map.ids[map.index(ci, cj)];
    for (int dj = -r; dj <= r; ++dj) {
      for (int di = -r; di <= r; ++di) {
        const std::size_t k =
            map.index(std::clamp(ci + di, 0, n - 1), std::clamp(cj + dj, 0, n - 1));
        ++compared;
        if (limit <= double(map.depth[k])) {
          ++lit;
        } else if (answer.occluder == kBackgroundId) {
          answer.occluder = map.ids[k];
        }
      }
    }
    counts.depth_compares += std::uint64_t(compared);
    answer.visible = double(lit) / double(compared);
    return answer;
  }

  std::vector<ShadowMapView> depth_maps(std::size_t light) const override {
    std::vector<ShadowMapView> out;
    if (light >= maps_.size()) return out;
    for (const DepthMap& m : maps_[light])
      out.push_back({m.label, m.view.width, m.view.height, m.depth});
    return out;
  }

 private:
  std::vector<Light> lights_;
  Settings settings_;
  std::vector<std::vector<DepthMap>> maps_;  // [light][view]
};

class ShadowZBuffer final : public ShadowMethod {
 public:
  explicit ShadowZBuffer(PreparedMaps::Settings s) : settings_(s) {}
  std::unique_ptr<PreparedShadows> prepare(const Scene& scene, const ScreenScene&,
                                           const Lighting& lighting) const override {
    return std::make_unique<PreparedMaps>(scene, lighting, settings_);
  }

 private:
  PreparedMaps::Settings settings_;
};
}  // namespace

ShadowInfo shadow_zbuffer_info() {
  ShadowInfo info;
  info.name = "shadow-zbuffer";
  info.summary =
      "a depth map from each light (six for a point light); lit where not behind it, less a bias";
  info.options = {
      {"resolution", "texels along each side of a light's depth map (16..4096)", "512", {}},
      {"bias", "constant depth bias, in world units (0..10)", "0", {}},
      {"slope-bias",
       "depth bias in texels along the slope the light sees: texel size x tan(theta) (0..100)",
       "0",
       {}},
      {"pcf",
       "percentage-closer filtering: the comparison averaged over N x N texels (odd, 1..9)",
       "1",
       {}},
      {"depth-format",
       "float32: eye depth as a float; fixed24, fixed16: window depth in 2^24 or 2^16 steps",
       "float32",
       {"float32", "fixed24", "fixed16"}},
      {"visibility",
       "the visibility algorithm that draws the maps (any registered one)",
       "zbuffer",
       {}},
  };
  info.create = [](const OptionValues& o) {
    PreparedMaps::Settings s;
    s.resolution = int(whole_number_option("shadow-zbuffer", o, "resolution", 16, 4096));
    s.bias = number_option("shadow-zbuffer", o, "bias", 0.0, 10.0);
    s.slope_bias = number_option("shadow-zbuffer", o, "slope-bias", 0.0, 100.0);
    s.pcf = int(whole_number_option("shadow-zbuffer", o, "pcf", 1, 9));
    if (s.pcf % 2 == 0)
      throw UsageError("shadow-zbuffer: pcf must be odd (1, 3, 5, 7 or 9), not " + o.at("pcf"));
    const std::string& f = o.at("depth-format");
    s.format = f == "fixed24"   ? DepthFormat::fixed24
               : f == "fixed16" ? DepthFormat::fixed16
                                : DepthFormat::float32;
    s.visibility = &VisibilityRegistry::instance().get(o.at("visibility"));
    return std::make_unique<ShadowZBuffer>(s);
  };
  return info;
}

}  // namespace cgw
