// Foley et al. (2nd ed.) Fig. 13.36 and 13.37, after Smith (1978). The inverse finds the largest
// (m2) and smallest (m1) channel from L and S, then reads each channel off the piecewise-linear
// profile of the hexagon at its hue: R at H + 120, G at H, B at H - 120.
#include "color/hsl.h"

#include <algorithm>

#include "color/hue.h"

namespace cgw {
namespace {

constexpr double kThirdTurn = kHueTurn / 3.0;  // 120 degrees between the primaries

// Foley's Value(n1, n2, hue): one channel of the double hexcone at this hue.
double channel_at(double m1, double m2, double hue) {
  const double h = wrap_hue(hue);
  if (h < kHueSector) return m1 + (m2 - m1) * h / kHueSector;                             // rising
  if (h < 3.0 * kHueSector) return m2;                                                    // top
  if (h < 4.0 * kHueSector) return m1 + (m2 - m1) * (4.0 * kHueSector - h) / kHueSector;  // falling
  return m1;                                                                              // bottom
}

}  // namespace

glm::dvec3 rgb_to_hsl(const glm::dvec3& rgb) {
  const double max = std::max({rgb.r, rgb.g, rgb.b});
  const double min = std::min({rgb.r, rgb.g, rgb.b});
  const double delta = max - min;
  const double l = (max + min) / 2.0;
  if (delta <= 0.0) return {0.0, 0.0, l};
  const double s = l <= 0.5 ? delta / (max + min) : delta / (2.0 - max - min);
  return {hexcone_hue(rgb, max, delta), s, l};
}

glm::dvec3 hsl_to_rgb(const glm::dvec3& hsl) {
  const double h = hsl.x, s = hsl.y, l = hsl.z;
  if (s <= 0.0) return glm::dvec3(l);
  const double m2 = l <= 0.5 ? l * (1.0 + s) : l + s - l * s;
  const double m1 = 2.0 * l - m2;
  return {channel_at(m1, m2, h + kThirdTurn), channel_at(m1, m2, h),
          channel_at(m1, m2, h - kThirdTurn)};
}

}  // namespace cgw
