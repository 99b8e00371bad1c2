// The ray-tracing family: a stage of the frame after visibility that replaces the shading of each
// pixel by the colour of a tree of rays (chapter 9's recursive ray tracing):
//   none     no rays beyond visibility; the shading stage colours the frame
//   whitted  Whitted 1980, the notes' RayTracing(start, direction, weight, colour): the local
//            term at each hit, plus Kr times the reflected ray's colour and Kt times the refracted
//            ray's, recursing with the weights multiplied, to a depth and a weight limit
// The family's reference is not a member: it is whitted itself, traced deep (max-depth 32,
// min-weight 1e-6), so that each limit's error is what it cuts off (frame/recipe.h).
#pragma once

#include <functional>
#include <string>
#include <vector>

#include "common/options.h"
#include "family/registry.h"
#include "raytrace/optics.h"

namespace cgw {

// The limits every setting is checked against.
inline constexpr int kMaxRayDepth = 64;        // bounces below the primary ray
inline constexpr int kMaxUniformSamples = 16;  // uniform: n x n per pixel, n at most this
inline constexpr int kMaxAdaptiveLevels = 4;   // adaptive: a pixel split into at most 4^4
inline constexpr int kMaxNestedMedia = 8;      // solids inside solids a ray can be in
inline constexpr double kDeepReferenceWeight = 1e-6;
inline constexpr int kDeepReferenceDepth = 32;

enum class PrimaryRays {
  visibility,  // the visibility stage's answer at each pixel centre (the surface buffer)
  cast,        // an eye ray through each sample cast through the world-space caster
};
enum class RayShadows {
  rays,      // a shadow ray to each light; any surface between hides it (Whitted's)
  filtered,  // the same, but a transparent surface between passes its mean Kt (POV-Ray's rule)
  stage,     // S_i from the frame's shadow stage (shadow-zbuffer, shadow-polygons, ...)
  none,      // every light reaches every point it faces
};
enum class AntiAliasing {
  none,      // one sample at the pixel centre
  uniform,   // n x n samples at the centres of a regular grid in the pixel
  adaptive,  // Whitted's: the pixel's corners, split into four where they differ
};

struct RaytraceSettings {
  bool enabled = false;  // none: false
  int max_depth = 5;     // bounces: the primary ray is depth 0, its children 1, ...
  double min_weight = 0.004;
  FresnelMode fresnel = FresnelMode::none;
  PrimaryRays primary = PrimaryRays::visibility;
  RayShadows shadows = RayShadows::rays;
  AntiAliasing antialiasing = AntiAliasing::none;
  int samples = 2;          // uniform: n per side
  double threshold = 0.05;  // adaptive: largest channel difference (linear) left unsplit
  int max_level = 2;        // adaptive: splits of a pixel at most
  std::string caster = "bvh-fast";
  int threads = 1;
};

struct RaytraceInfo {
  std::string name;
  std::string summary;
  bool is_reference = false;
  std::vector<OptionSpec> options = {};
  std::function<RaytraceSettings(const OptionValues&)> create = {};
};

using RaytraceRegistry = Registry<RaytraceInfo>;

RaytraceInfo none_raytrace_info();
RaytraceInfo whitted_raytrace_info();

// The settings of a choice, checked (UsageError naming the option and its range).
RaytraceSettings raytrace_settings(const std::string& name, const OptionValues& options);

}  // namespace cgw
