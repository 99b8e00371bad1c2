#include "raytrace/raytraced_frame.h"

#include <algorithm>
#include <chrono>

#include "common/bands.h"
#include "measure/timing.h"
#include "pipeline/view_transform.h"
#include "shadow/shadow_method.h"
#include "texture/filter_cache.h"
#include "texture/surface_mapping.h"

namespace cgw {

namespace {
double ms_since(std::chrono::steady_clock::time_point t0) {
  return std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count();
}

double channel_spread(const glm::dvec3 (&c)[4]) {
  double spread = 0.0;
  for (int ch = 0; ch < 3; ++ch) {
    const double lo = std::min({c[0][ch], c[1][ch], c[2][ch], c[3][ch]});
    const double hi = std::max({c[0][ch], c[1][ch], c[2][ch], c[3][ch]});
    spread = std::max(spread, hi - lo);
  }
  return spread;
}

// Everything a frame's rays share: the caster, the shadow rays through it, the texture filters.
class FrameTracer {
 public:
  FrameTracer(const RaytraceInput& in, const RaytraceSettings& s)
      : in_(in),
        settings_(s),
        eye_to_world_(glm::inverse(in.screen.view.view)),
        caster_(make_world_caster(s.caster, in.scene)),
        lighting_(in.lighting) {
    if (s.shadows == RayShadows::rays || s.shadows == RayShadows::filtered) {
      shadows_ = shadow_rays_through(caster_, in.scene, in.lighting, 1e-9,
                                     s.shadows == RayShadows::filtered);
      lighting_.shadow = shadows_.get();
    } else if (s.shadows == RayShadows::none) {
      lighting_.shadow = nullptr;
    }
    if (in.textures) {
      filters_ = std::make_unique<FilterCache>(in.scene, *in.textures, in.filter);
      filter_of_.resize(in.scene.polygons.size() + 1, nullptr);
      for (const Polygon& p : in.scene.polygons) {
        if (p.texture >= 0 && !p.uvs.empty()) filter_of_[p.id] = &filters_->for_polygon(p);
      }
      mappings_ = surface_mappings(in.scene, in.screen);
    }
    tracer_ = std::make_unique<RayTracer>(
        in.scene, *caster_, in.model, lighting_, s,
        [this](const Polygon& p, const glm::dvec2& uv, const PixelSample* sample) {
          return texel(p, uv, sample);
        });
  }

  std::uint64_t triangles() const { return caster_->triangles().triangles.size(); }
  const WorldRayCaster& caster() const { return *caster_; }
  // The eye rays the visibility stage answered are logged too: another caster would cast them.
  void log_rays(std::vector<LoggedRay>* log) {
    log_ = log;
    tracer_->log_rays(log);
  }

  // The eye ray through window point (x, y), clipped to [near, far] as visibility clips.
  WorldRay eye_ray(double x, double y) const {
    const EyeRay eye = eye_ray_through(in_.screen.view, x, y);
    const Camera& camera = in_.scene.camera;
    return {glm::dvec3(eye_to_world_ * glm::dvec4(eye.origin, 1.0)),
            glm::dvec3(eye_to_world_ * glm::dvec4(eye.direction, 0.0)), camera.near, camera.far,
            kBackgroundId};
  }

  // Pixel (i, j)'s centre, by the visibility stage's hit or by a cast ray.
  glm::dvec3 centre(int i, int j, RaytraceCounts& counts, RayTree* tree) const {
    ++counts.samples;
    const WorldRay ray = eye_ray(i + 0.5, j + 0.5);
    if (settings_.primary == PrimaryRays::cast)
      return tracer_->trace(ray, {i + 0.5, j + 0.5, 1.0}, counts, tree);
    if (log_) log_->push_back({ray, false});
    const std::size_t k = in_.visible.index(i, j);
    const PolygonId id = in_.visible.ids[k];
    if (id == kBackgroundId || id > in_.scene.polygons.size()) {
      ++counts.primary;
      ++counts.rays_at_depth[0];
      ++counts.missed;
      if (tree) {
        RayNode n;
        n.origin = ray.origin;
        n.direction = glm::normalize(ray.direction);
        n.end = RayEnd::missed;
        n.color = glm::dvec3(in_.scene.image.background);
        tree->nodes.push_back(n);
        tree->color = n.color;
      }
      return glm::dvec3(in_.scene.image.background);
    }
    const SurfaceBuffer& s = *in_.surface;
    SurfaceHit hit;
    hit.point = s.position[k];
    const glm::dvec3 n(s.normal[k]);
    hit.normal = glm::length(n) > 0.0 ? glm::normalize(n) : s.face_normal(k);
    hit.polygon = id;
    hit.t =
        glm::dot(hit.point - ray.origin, ray.direction) / glm::dot(ray.direction, ray.direction);
    if (in_.textured && in_.textured->textured[k]) hit.texel = glm::dvec3(in_.textured->color[k]);
    return tracer_->shade(ray, hit, counts, tree);
  }

  glm::dvec3 cast_at(double x, double y, double footprint_scale, RaytraceCounts& counts) const {
    ++counts.samples;
    return tracer_->trace(eye_ray(x, y), {x, y, footprint_scale}, counts, nullptr);
  }

  // Whitted's adaptive square: corners c (x0,y0), (x1,y0), (x0,y1), (x1,y1).
  glm::dvec3 adaptive(double x0, double y0, double size, const glm::dvec3 (&c)[4], int level,
                      RaytraceCounts& counts) const {
    if (level >= settings_.max_level || channel_spread(c) <= settings_.threshold)
      return 0.25 * (c[0] + c[1] + c[2] + c[3]);
    ++counts.aa_splits;
    const double h = 0.5 * size;
    const double scale = std::pow(0.5, level + 1);
    const glm::dvec3 top = cast_at(x0 + h, y0, scale, counts);
    const glm::dvec3 left = cast_at(x0, y0 + h, scale, counts);
    const glm::dvec3 mid = cast_at(x0 + h, y0 + h, scale, counts);
    const glm::dvec3 right = cast_at(x0 + size, y0 + h, scale, counts);
    const glm::dvec3 bottom = cast_at(x0 + h, y0 + size, scale, counts);
    const glm::dvec3 q0[4] = {c[0], top, left, mid}, q1[4] = {top, c[1], mid, right},
                     q2[4] = {left, mid, c[2], bottom}, q3[4] = {mid, right, bottom, c[3]};
    return 0.25 * (adaptive(x0, y0, h, q0, level + 1, counts) +
                   adaptive(x0 + h, y0, h, q1, level + 1, counts) +
                   adaptive(x0, y0 + h, h, q2, level + 1, counts) +
                   adaptive(x0 + h, y0 + h, h, q3, level + 1, counts));
  }

 private:
  std::optional<glm::dvec3> texel(const Polygon& p, const glm::dvec2& uv,
                                  const PixelSample* sample) const {
    const TextureFilter* filter = p.id < filter_of_.size() ? filter_of_[p.id] : nullptr;
    if (!filter) return std::nullopt;
    Footprint f{uv, {0.0, 0.0}, {0.0, 0.0}};
    // A primary ray's hit: the footprint the texturing stage would use at its window point.
    if (sample && mappings_[p.id]) {
      if (const auto at = mappings_[p.id]->at(sample->x, sample->y)) {
        f = *at;
        f.duv_dx *= sample->footprint_scale;
        f.duv_dy *= sample->footprint_scale;
      }
    }
    SampleCounters ignored;
    return glm::dvec3(combine(p.texture_combine, p.color, filter->sample(f, ignored)));
  }

  const RaytraceInput& in_;
  RaytraceSettings settings_;
  glm::dmat4 eye_to_world_;
  std::shared_ptr<const WorldRayCaster> caster_;
  Lighting lighting_;
  std::unique_ptr<PreparedShadows> shadows_;
  std::unique_ptr<FilterCache> filters_;
  std::vector<const TextureFilter*> filter_of_;
  std::vector<std::optional<SurfaceMapping>> mappings_;
  std::unique_ptr<RayTracer> tracer_;
  std::vector<LoggedRay>* log_ = nullptr;
};

void check_input(const RaytraceInput& in, const RaytraceSettings& s) {
  if (s.primary == PrimaryRays::visibility && s.antialiasing == AntiAliasing::none &&
      in.surface == nullptr)
    throw std::logic_error("raytrace: primary=visibility needs the surface buffer");
}

// The deepest depth with rays counted between two snapshots, + 1 (0 when none).
std::uint32_t deepest(const RaytraceCounts& before, const RaytraceCounts& after) {
  for (std::size_t d = after.rays_at_depth.size(); d-- > 0;) {
    if (after.rays_at_depth[d] != before.rays_at_depth[d]) return std::uint32_t(d + 1);
  }
  return 0;
}
}  // namespace

RaytracedFrame raytrace_frame(const RaytraceInput& in, const RaytraceSettings& s, int repeat) {
  check_input(in, s);
  RaytracedFrame f;
  f.width = in.visible.width;
  f.height = in.visible.height;
  const std::size_t n = std::size_t(f.width) * std::size_t(f.height);
  const auto t0 = std::chrono::steady_clock::now();
  const FrameTracer tracer(in, s);
  f.build_ms = ms_since(t0);
  f.triangles = tracer.triangles();
  std::vector<double> samples;
  for (int r = 0; r < std::max(repeat, 1); ++r) {
    const auto t1 = std::chrono::steady_clock::now();
    f.color.assign(n, glm::vec3(0.0f));
    f.rays.assign(n, 0);
    f.depth.assign(n, 0);
    // Adaptive: the corner rays first, each shared by the four pixels around it.
    std::vector<glm::dvec3> corners;
    std::vector<RaytraceCounts> corner_counts(std::size_t(std::max(s.threads, 1)));
    if (s.antialiasing == AntiAliasing::adaptive) {
      const int cw = f.width + 1;
      corners.resize(std::size_t(cw) * std::size_t(f.height + 1));
      run_in_bands(f.height + 1, s.threads, [&](int band, int row_begin, int row_end) {
        for (int j = row_begin; j < row_end; ++j) {
          for (int i = 0; i < cw; ++i)
            corners[std::size_t(j) * std::size_t(cw) + std::size_t(i)] =
                tracer.cast_at(i, j, 1.0, corner_counts[std::size_t(band)]);
        }
      });
    }
    std::vector<RaytraceCounts> bands(std::size_t(std::max(s.threads, 1)));
    run_in_bands(f.height, s.threads, [&](int band, int row_begin, int row_end) {
      RaytraceCounts& counts = bands[std::size_t(band)];
      for (int j = row_begin; j < row_end; ++j) {
        for (int i = 0; i < f.width; ++i) {
          const std::size_t k = in.visible.index(i, j);
          const RaytraceCounts before = counts;
          glm::dvec3 c(0.0);
          switch (s.antialiasing) {
            case AntiAliasing::none:
              c = tracer.centre(i, j, counts, nullptr);
              break;
            case AntiAliasing::uniform: {
              const int m = s.samples;
              for (int b = 0; b < m; ++b) {
                for (int a = 0; a < m; ++a)
                  c += tracer.cast_at(i + (a + 0.5) / m, j + (b + 0.5) / m, 1.0 / m, counts);
              }
              c /= double(m * m);
              break;
            }
            case AntiAliasing::adaptive: {
              const std::size_t cw = std::size_t(f.width + 1);
              const glm::dvec3 q[4] = {corners[std::size_t(j) * cw + std::size_t(i)],
                                       corners[std::size_t(j) * cw + std::size_t(i) + 1],
                                       corners[std::size_t(j + 1) * cw + std::size_t(i)],
                                       corners[std::size_t(j + 1) * cw + std::size_t(i) + 1]};
              c = tracer.adaptive(i, j, 1.0, q, 0, counts);
              break;
            }
          }
          f.color[k] = glm::vec3(c);
          f.rays[k] = std::uint32_t(counts.rays() - before.rays());
          f.depth[k] = deepest(before, counts);
        }
      }
    });
    RaytraceCounts total;
    for (const RaytraceCounts& b : corner_counts) total += b;
    for (const RaytraceCounts& b : bands) total += b;
    f.counts = total;
    samples.push_back(ms_since(t1));
  }
  f.trace_ms = summarize_times(samples).median_ms;
  return f;
}

std::vector<LoggedRay> raytrace_rays(const RaytraceInput& in, const RaytraceSettings& s) {
  RaytraceSettings centre = s;
  centre.antialiasing = AntiAliasing::none;
  centre.threads = 1;
  check_input(in, centre);
  FrameTracer tracer(in, centre);
  std::vector<LoggedRay> log;
  tracer.log_rays(&log);
  RaytraceCounts counts;
  for (int j = 0; j < in.visible.height; ++j) {
    for (int i = 0; i < in.visible.width; ++i) tracer.centre(i, j, counts, nullptr);
  }
  return log;
}

RayTree trace_pixel(const RaytraceInput& in, const RaytraceSettings& s, int x, int y) {
  RaytraceSettings centre = s;
  centre.antialiasing = AntiAliasing::none;
  centre.threads = 1;
  check_input(in, centre);
  const FrameTracer tracer(in, centre);
  RayTree tree;
  tree.pixel_x = x;
  tree.pixel_y = y;
  RaytraceCounts counts;
  tracer.centre(x, y, counts, &tree);
  return tree;
}

}  // namespace cgw
