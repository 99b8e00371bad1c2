// The Gaussian pixel weight that `ewa` uses and the Gaussian-weighted truth integrates, over the
// unit disc (r = 1 one pixel from the centre, along the footprint's axes):
//   w(r) = exp(-alpha r^2) - exp(-alpha) for r < 1, else 0,
// so it falls continuously to 0 at r = 1 (Heckbert 1989; pbrt's table). Its width is alpha's:
// alpha = 6 gives a per-axis variance of 0.080 pixel^2, about the pixel box's 1/12 = 0.083, so it
// weighs a footprint as wide as the box truth does; pbrt's alpha = 2 gives 0.136, 1.6 times the
// box's, and blurs against a box truth.
#pragma once

#include <cmath>

namespace cgw {

inline constexpr double kBoxMatchedGaussAlpha = 6.0;

inline double gaussian_pixel_weight(double r2, double alpha) {
  return r2 < 1 ? std::exp(-alpha * r2) - std::exp(-alpha) : 0.0;
}

}  // namespace cgw
