// The family's reference: each pixel's texture colour integrated over the pixel's exact
// footprint, i.e. the average over the pixel square of the base level (bilinear
// reconstruction, the texture's wrap modes) seen through the exact perspective mapping,
// estimated with n x n stratified sub-samples (n = `per_axis`). Sub-samples whose ray misses the
// plane (beyond the horizon) are left out. It is not a registered filter: it needs the pixel's
// whole footprint, not the derivative parallelogram at its centre.
// Two variants exist to measure against: nearest reconstruction (the texels as little squares,
// which is what the checker's closed form integrates, checker_closed_form.h), and a Gaussian
// pixel weight in place of the box (what `ewa` approximates).
#pragma once

#include "texture/gaussian_weight.h"
#include "texture/textured_render.h"

namespace cgw {

inline constexpr int kDefaultSupersample = 16;
inline constexpr int kMaxSupersample = 64;

// How the base level is read between texel centres.
enum class TruthReconstruction { bilinear, nearest };
// How sub-samples are weighted. box: uniform over the pixel square. gaussian: ewa's weight
// (gaussian_weight.h) over the disc of radius 1 pixel around the centre, r in window pixels,
// sampled on n x n strata of the 2 x 2 pixels around the centre.
enum class TruthWeight { box, gaussian };

struct TruthOptions {
  int per_axis = kDefaultSupersample;
  TruthReconstruction reconstruction = TruthReconstruction::bilinear;
  TruthWeight weight = TruthWeight::box;
  double gaussian_alpha = kBoxMatchedGaussAlpha;
};

// Throws UsageError unless 1 <= per_axis <= kMaxSupersample.
TexturedFrame supersampled_truth(const Scene& scene, const ScreenScene& screen,
                                 const VisibilityFrame& visible,
                                 const std::vector<Texture>& textures, const TruthOptions& options);
inline TexturedFrame supersampled_truth(const Scene& scene, const ScreenScene& screen,
                                        const VisibilityFrame& visible,
                                        const std::vector<Texture>& textures,
                                        int per_axis = kDefaultSupersample) {
  return supersampled_truth(scene, screen, visible, textures, TruthOptions{per_axis});
}

}  // namespace cgw
