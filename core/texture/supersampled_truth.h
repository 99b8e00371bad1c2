// The family's reference: each pixel's texture colour integrated over the pixel's exact
// footprint, i.e. the average over the pixel square of the base level (bilinear
// reconstruction, the texture's wrap modes) seen through the exact perspective mapping,
// estimated with n x n stratified sub-samples (n = `per_axis`). Sub-samples whose ray misses the
// plane (beyond the horizon) are left out. It is not a registered filter: it needs the pixel's
// whole footprint, not the derivative parallelogram at its centre.
#pragma once

#include "texture/textured_render.h"

namespace cgw {

inline constexpr int kDefaultSupersample = 16;
inline constexpr int kMaxSupersample = 64;

// Throws UsageError unless 1 <= per_axis <= kMaxSupersample.
TexturedFrame supersampled_truth(const Scene& scene, const ScreenScene& screen, const VisibilityFrame& visible,
                                 const std::vector<Texture>& textures, int per_axis = kDefaultSupersample);

}  // namespace cgw
