// HSL (Foley's HLS), the double hexcone (色调 hue, 饱和度 saturation, 亮度 lightness): white and
// black are the two apexes, the pure hues lie on the rim at L = 0.5. Smith, "Color Gamut
// Transform Pairs", SIGGRAPH 1978; Foley, van Dam, Feiner, Hughes, Computer Graphics: Principles
// and Practice (2nd ed., 1990) §13.3.5, Fig. 13.36 (RGB_To_HLS) and 13.37 (HLS_To_RGB).
//   L = (max + min) / 2
//   S = (max - min) / (max + min) for L <= 0.5, else (max - min) / (2 - max - min)
//   H = the hexcone hue (color/hue.h)
// Channels in the order H, S, L: H in degrees [0, 360), S and L in [0, 1]; a grey has H = S = 0.
#pragma once

#include <glm/glm.hpp>

namespace cgw {

glm::dvec3 rgb_to_hsl(const glm::dvec3& rgb);
glm::dvec3 hsl_to_rgb(const glm::dvec3& hsl);

}  // namespace cgw
