// Foley et al. (2nd ed.) Fig. 13.33 and 13.34, after Smith (1978): the hexcone seen from above
// is a hexagon; the value is the height, the saturation the distance out from the grey axis
// relative to the hexagon at that height.
#include "color/hsv.h"

#include <algorithm>
#include <cmath>

#include "color/hue.h"

namespace cgw {

glm::dvec3 rgb_to_hsv(const glm::dvec3& rgb) {
  const double max = std::max({rgb.r, rgb.g, rgb.b});
  const double min = std::min({rgb.r, rgb.g, rgb.b});
  const double delta = max - min;
  const double v = max;
  const double s = max > 0.0 ? delta / max : 0.0;
  const double h = delta > 0.0 ? hexcone_hue(rgb, max, delta) : 0.0;
  return {h, s, v};
}

glm::dvec3 hsv_to_rgb(const glm::dvec3& hsv) {
  const double s = hsv.y, v = hsv.z;
  if (s <= 0.0) return glm::dvec3(v);
  const double sectors = wrap_hue(hsv.x) / kHueSector;  // in [0, 6)
  const double i = std::floor(sectors);
  const double f = sectors - i;  // how far into the sector
  const double p = v * (1.0 - s);
  const double q = v * (1.0 - s * f);
  const double t = v * (1.0 - s * (1.0 - f));
  switch (static_cast<int>(i)) {
    case 0:
      return {v, t, p};
    case 1:
      return {q, v, p};
    case 2:
      return {p, v, t};
    case 3:
      return {p, q, v};
    case 4:
      return {t, p, v};
    default:
      return {v, p, q};
  }
}

}  // namespace cgw
