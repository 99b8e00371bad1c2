// Palette for polygons without a colour. Stepping the hue by the golden ratio's conjugate puts
// each new id into the largest gap left by the ids before it (the three-distance theorem), so
// consecutive and nearby ids always get clearly different hues.
#include <cmath>

#include "scene/scene.h"

namespace cgw {

namespace {
constexpr double kInverseGoldenRatio = 0.6180339887498949;  // (sqrt(5) - 1) / 2
// Channel range: dark enough to read against white, bright enough to read against the default
// background, and never pure black or white, which algorithms use as markers.
constexpr double kMinChannel = 0.25;
constexpr double kMaxChannel = 0.95;
constexpr double kHueSectors = 6.0;  // the colour wheel's six primary/secondary sectors

// HSV to RGB with value = kMaxChannel and saturation chosen so the smallest channel is
// kMinChannel (the "hsv2rgb alternative" formula, Wikipedia "HSL and HSV", section "HSV to RGB").
double channel(double hue, double n) {
  const double k = std::fmod(n + hue * kHueSectors, kHueSectors);
  const double ramp = std::fmax(0.0, std::fmin(std::fmin(k, 4.0 - k), 1.0));
  return kMaxChannel - (kMaxChannel - kMinChannel) * ramp;
}
}  // namespace

glm::vec3 default_polygon_color(PolygonId id) {
  const double hue = std::fmod(static_cast<double>(id) * kInverseGoldenRatio, 1.0);
  return {static_cast<float>(channel(hue, 5.0)), static_cast<float>(channel(hue, 3.0)),
          static_cast<float>(channel(hue, 1.0))};
}

}  // namespace cgw
