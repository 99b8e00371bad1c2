// The shadow stage's answer at every pixel, kept beside a frame so that two shadow methods can be
// compared point for point whatever the shading method asked: S_i for each light at the pixel's
// surface point (the surface buffer's position and renormalised normal), for the lights that face
// that point; and the comparison against the reference's, by kind of error:
//   acne      the reference lights the point, the method shadows it with the point's own polygon
//             (a surface shadowing itself: the depth map's texel lies in front of the point)
//   aliasing  the reference lights the point, the method shadows it with another polygon (a
//             shadow's edge in the wrong place: the map's texels are too coarse there)
//   leak      the reference shadows the point, the method lights it (peter-panning, light leaks)
#pragma once

#include <cstdint>
#include <vector>

#include "illumination/illumination_model.h"
#include "shading/surface_buffer.h"
#include "visibility/frame.h"

namespace cgw {

inline constexpr float kLightFacesAway = -1.0f;  // the light does not reach the point anyway

struct ShadowFactors {
  std::size_t lights = 0;
  std::vector<float> factor;        // [pixel * lights + light]: S_i in [0,1], or kLightFacesAway
  std::vector<PolygonId> occluder;  // the same places: ShadowAnswer::occluder
  float at(std::size_t pixel, std::size_t light) const { return factor[pixel * lights + light]; }
};

ShadowFactors shadow_factors(const Scene& scene, const SurfaceBuffer& surface,
                             const VisibilityFrame& visible, const Lighting& lighting);

// Per pixel, which kinds of error any of its lights shows (bits).
enum ShadowErrorBits : std::uint8_t { kShadowAcne = 1, kShadowLeak = 2, kShadowAliasing = 4 };

struct ShadowComparison {
  std::uint64_t compared =
      0;                   // (pixel, light) pairs where both see the same polygon facing the light
  std::uint64_t acne = 0;  // pairs with S_ref - S >= 0.5, shadowed by the point's own polygon
  std::uint64_t aliasing = 0;     // pairs with S_ref - S >= 0.5, shadowed by another polygon
  std::uint64_t leaks = 0;        // pairs with S - S_ref >= 0.5
  std::uint64_t acne_pixels = 0;  // pixels with acne from any light
  std::uint64_t aliasing_pixels = 0;
  std::uint64_t leak_pixels = 0;
  double mean_abs_difference = 0;  // |S - S_ref| over the pairs compared
  std::vector<std::uint8_t> kind;  // per pixel: ShadowErrorBits
};
ShadowComparison compare_shadow_factors(const ShadowFactors& method, const ShadowFactors& reference,
                                        const VisibilityFrame& method_ids,
                                        const VisibilityFrame& reference_ids);

}  // namespace cgw
