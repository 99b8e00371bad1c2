// The hue both hexcone models share (Smith, "Color Gamut Transform Pairs", SIGGRAPH 1978; Foley
// et al., 2nd ed., Fig. 13.33 and 13.36): the angle around the grey axis, in degrees, measured
// in six 60-degree sectors from red (0) through yellow (60), green (120), cyan (180), blue (240)
// and magenta (300), according to which channel is largest.
#pragma once

#include <cmath>
#include <glm/glm.hpp>

namespace cgw {

inline constexpr double kHueTurn = 360.0;   // degrees; hue lies in [0, 360)
inline constexpr double kHueSector = 60.0;  // one side of the hexagon

// max and delta = max - min of rgb's channels; delta must be > 0 (a grey has no hue).
inline double hexcone_hue(const glm::dvec3& rgb, double max, double delta) {
  double sectors = 0.0;
  if (rgb.r == max) {
    sectors = (rgb.g - rgb.b) / delta;  // between yellow and magenta
  } else if (rgb.g == max) {
    sectors = 2.0 + (rgb.b - rgb.r) / delta;  // between cyan and yellow
  } else {
    sectors = 4.0 + (rgb.r - rgb.g) / delta;  // between magenta and cyan
  }
  const double h = sectors * kHueSector;
  return h < 0.0 ? h + kHueTurn : h;
}

// Any angle into [0, 360).
inline double wrap_hue(double h) {
  if (h >= 0.0 && h < kHueTurn) return h;
  const double w = h - kHueTurn * std::floor(h / kHueTurn);
  return w >= kHueTurn ? 0.0 : w;
}

}  // namespace cgw
