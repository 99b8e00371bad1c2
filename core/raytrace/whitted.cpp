// Whitted's ray tracer as a choice of the frame recipe: its options and their limits. The tracer
// itself is ray_tracer.h; the frame around it (primary rays, anti-aliasing) raytraced_frame.h.
#include "raytrace/raytrace_method.h"
#include "shading/shading_method.h"

namespace cgw {

namespace {
constexpr const char* kName = "whitted";
}

RaytraceInfo whitted_raytrace_info() {
  RaytraceInfo info;
  info.name = kName;
  info.summary =
      "Whitted 1980: local term + Kr x reflected + Kt x refracted ray, to a depth and a weight "
      "limit, shadow rays to each light";
  info.options = {
      {"max-depth",
       "bounces below the primary ray (0: ray casting only, the local term with shadows; 0..64)",
       "5",
       {}},
      {"min-weight",
       "a child ray whose weight (the product of the Kr/Kt maxima above it) falls below this is "
       "not cast (0..1)",
       "0.004",
       {}},
      {"fresnel",
       "none: the material's constant Kr and Kt (the notes'); exact: the Fresnel equations "
       "divide Kt between the two rays; schlick: Schlick's approximation of them",
       "none",
       {"none", "exact", "schlick"}},
      {"primary",
       "visibility: the visibility stage's hit at each pixel centre; cast: eye rays through the "
       "world-space caster (the two agree)",
       "visibility",
       {"visibility", "cast"}},
      {"shadows",
       "rays: a shadow ray per light, any surface hides it; filtered: a transparent surface "
       "passes its mean Kt (no refraction, POV-Ray's rule); stage: the frame's shadow stage; "
       "none",
       "rays",
       {"rays", "filtered", "stage", "none"}},
      {"aa",
       "none: the pixel centre; uniform: n x n cast samples; adaptive: Whitted's corners, split "
       "where they differ",
       "none",
       {"none", "uniform", "adaptive"}},
      {"samples", "uniform: samples per side of a pixel (1..16)", "2", {}},
      {"threshold",
       "adaptive: the largest difference of a channel (linear, 0..1) between corners left "
       "unsplit",
       "0.05",
       {}},
      {"max-level", "adaptive: how often a pixel may be split into four (0..4)", "2", {}},
      {"caster",
       "the world-space caster every ray goes through: bvh-fast, kdtree or brute-force (the "
       "same hits)",
       "bvh-fast",
       {"bvh-fast", "kdtree", "brute-force"}},
      threads_option()};
  info.create = [](const OptionValues& o) {
    RaytraceSettings s;
    s.enabled = true;
    s.max_depth = int(whole_number_option(kName, o, "max-depth", 0, kMaxRayDepth));
    s.min_weight = number_option(kName, o, "min-weight", 0.0, 1.0);
    s.fresnel = *fresnel_mode_from_string(o.at("fresnel"));
    s.primary = o.at("primary") == "cast" ? PrimaryRays::cast : PrimaryRays::visibility;
    const std::string& shadows = o.at("shadows");
    s.shadows = shadows == "filtered" ? RayShadows::filtered
                : shadows == "stage"  ? RayShadows::stage
                : shadows == "none"   ? RayShadows::none
                                      : RayShadows::rays;
    const std::string& aa = o.at("aa");
    s.antialiasing = aa == "uniform"    ? AntiAliasing::uniform
                     : aa == "adaptive" ? AntiAliasing::adaptive
                                        : AntiAliasing::none;
    s.samples = int(whole_number_option(kName, o, "samples", 1, kMaxUniformSamples));
    s.threshold = number_option(kName, o, "threshold", 0.0, 1.0);
    s.max_level = int(whole_number_option(kName, o, "max-level", 0, kMaxAdaptiveLevels));
    s.caster = o.at("caster");
    s.threads = threads_from(kName, o);
    return s;
  };
  return info;
}

}  // namespace cgw
