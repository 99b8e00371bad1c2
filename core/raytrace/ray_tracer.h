// The recursion of Whitted's ray tracer, for one ray at a time (the frame around it, with its
// primary rays and anti-aliasing, is raytraced_frame.h):
//
//   colour(ray, depth, weight):
//     no hit                      -> the background colour
//     hit                         -> I_local + Kr x colour(reflected, depth + 1, weight max(Kr))
//                                            + Kt x colour(refracted, depth + 1, weight max(Kt))
//   a child is not cast when depth + 1 > max-depth or its weight < min-weight (counted apart).
//
// The notes' pseudo-code returns black for a ray that hits nothing; a ray that leaves the scene
// sees what a primary ray sees there, the background, so a mirror shows the background where it
// reflects empty space (black would draw a dark frame around every mirror in front of a light
// background, and make a reflection differ from the direct view of the same empty space).
//
// The local term is the frame's illumination model at the hit, with the shading normal facing
// the incoming ray and V = -d, and S_i from the setting's shadows (shadow rays through the same
// caster by default). Kr is the material's "reflection" (its mirror coefficient: the notes' Ks of
// the ray-tracing formula; the highlight's ks stays in the local term), Kt its "transmission".
//
// Which side: a polygon's plane normal by its winding (outward for a solid's faces, as scene
// surfaces and meshes wind them) says whether a ray enters or leaves. A lone transparent polygon
// with ior 1 is a thin sheet: the transmitted ray goes straight on and no medium changes. A face
// of a surface or a mesh, or any polygon of another index, bounds a solid; there the
// ray carries a stack of the media it is inside: entering pushes the material's index, leaving
// pops it, so eta = n(top) / n(material) entering and n(material) / n(below top) leaving (an air
// bubble in water leaves into water, not air). At total internal reflection Kt joins Kr: the
// light that cannot leave is reflected.
//
// Self-intersection: the world-space caster's rule: a ray leaving a surface excludes the polygon
// it leaves (accel/world_rays.h), and starts t_min along (a fraction of the scene's size).
#pragma once

#include <array>
#include <cstdint>
#include <functional>
#include <glm/glm.hpp>
#include <optional>
#include <vector>

#include "accel/world_rays.h"
#include "illumination/illumination_model.h"
#include "raytrace/ray_tree.h"
#include "raytrace/raytrace_method.h"
#include "texture/footprint.h"

namespace cgw {

// Plain counts, per thread, summed into raytrace/... counters.
struct RaytraceCounts {
  std::uint64_t primary = 0, reflected = 0, refracted = 0, shadow = 0;  // rays cast by kind
  std::uint64_t missed = 0;     // rays (not shadow rays) that hit nothing
  std::uint64_t by_weight = 0;  // child rays not cast: weight below min-weight
  std::uint64_t by_depth = 0;   // child rays not cast: deeper than max-depth
  std::uint64_t total_internal_reflections = 0;
  std::uint64_t media_overflows = 0;  // solids entered beyond kMaxNestedMedia (index not kept)
  std::uint64_t triangle_tests = 0;   // of every ray, shadow rays included
  std::uint64_t nodes_visited = 0;    // kdtree caster
  std::array<std::uint64_t, kMaxRayDepth + 1> rays_at_depth{};  // primary, reflected, refracted
  std::uint64_t samples = 0;    // primary samples (one per pixel without anti-aliasing)
  std::uint64_t aa_splits = 0;  // adaptive: squares split into four
  IlluminationCounts illumination;
  RaytraceCounts& operator+=(const RaytraceCounts& o);
  std::uint64_t rays() const { return primary + reflected + refracted + shadow; }
};

// A ray the tracer asked the caster about, for timing the same rays through another caster:
// `occlusion` for a shadow ray (any hit ends it), else the closest hit.
struct LoggedRay {
  WorldRay ray;
  bool occlusion = false;
};

// A surface point a ray found.
struct SurfaceHit {
  glm::dvec3 point{0.0};
  glm::dvec3 normal{0.0, 0.0, 1.0};  // shading normal, unit (either side)
  PolygonId polygon = kBackgroundId;
  double t = 0.0;
  std::optional<glm::dvec3> texel;  // the surface colour a texture gives there (replaces Ka, Kd)
};

// Where a primary ray was aimed: a window point and how its pixel's texture footprint is scaled
// (1 at one sample per pixel, 1/n with n x n).
struct PixelSample {
  double x = 0.0, y = 0.0;
  double footprint_scale = 1.0;
};

// A polygon's texture at a hit's uv, combined with its colour; nullopt where it has none.
// `sample`: the primary ray's window sample (the texturing stage's footprint applies); null for
// a secondary ray, which has no footprint (the texture is read at the point, magnified).
using TexelLookup = std::function<std::optional<glm::dvec3>(const Polygon&, const glm::dvec2& uv,
                                                            const PixelSample* sample)>;

class RayTracer {
 public:
  // All must outlive the tracer. `lighting.shadow` is the S_i the local term uses.
  RayTracer(const Scene& scene, const WorldRayCaster& caster, const IlluminationModel& model,
            const Lighting& lighting, const RaytraceSettings& settings, TexelLookup texel);

  // The colour along a primary ray cast through the caster (`tree`: record it there).
  glm::dvec3 trace(const WorldRay& ray, const PixelSample& sample, RaytraceCounts& counts,
                   RayTree* tree = nullptr) const;
  // The colour of a primary ray whose hit is known already (the visibility stage's).
  glm::dvec3 shade(const WorldRay& ray, const SurfaceHit& hit, RaytraceCounts& counts,
                   RayTree* tree = nullptr) const;
  // Where a secondary ray starts along its direction (a fraction of the scene's size).
  double t_min() const { return t_min_; }
  // Every ray asked of the caster from now on is appended to `log` (null: none), with a shadow
  // ray to each light a hit faces (as shadows=rays casts it). One thread only.
  void log_rays(std::vector<LoggedRay>* log) { log_ = log; }

 private:
  struct Media {
    std::array<double, kMaxNestedMedia> ior{};
    int size = 0;
    double top() const { return size > 0 ? ior[std::size_t(size - 1)] : 1.0; }
    double below_top() const { return size > 1 ? ior[std::size_t(size - 2)] : 1.0; }
  };
  struct Path {
    RayKind kind = RayKind::primary;
    int depth = 0;
    double weight = 1.0;
    glm::dvec3 throughput{1.0};
    Media media;
    int parent = -1;
  };
  glm::dvec3 cast(const WorldRay& ray, const Path& path, const PixelSample* sample,
                  RaytraceCounts& counts, RayTree* tree) const;
  glm::dvec3 shade_hit(const WorldRay& ray, const SurfaceHit& hit, const Path& path,
                       RaytraceCounts& counts, RayTree* tree, int node) const;
  // A child's colour times its coefficient, or 0 when a limit stops it (counted).
  glm::dvec3 child(RayKind kind, const glm::dvec3& origin, const glm::dvec3& direction,
                   PolygonId leaving, const glm::dvec3& coefficient, const Path& parent,
                   const Media& media, RaytraceCounts& counts, RayTree* tree, int node) const;
  void record_shadow_rays(const SurfacePointInput& in, int depth, const glm::dvec3& throughput,
                          RayTree& tree, int node) const;

  const Scene& scene_;
  const WorldRayCaster& caster_;
  const IlluminationModel& model_;
  const Lighting& lighting_;
  RaytraceSettings settings_;
  TexelLookup texel_;
  std::vector<glm::dvec3> plane_normal_;  // by polygon id, by winding
  std::vector<Material> material_;        // by polygon id
  std::vector<char> solid_;               // by polygon id: a face that bounds a solid
  double t_min_ = 0.0;
  std::vector<LoggedRay>* log_ = nullptr;
};

}  // namespace cgw
