// HSV, the user-oriented hexcone model (色调 hue, 饱和度 saturation, 明度 value): Smith, "Color
// Gamut Transform Pairs", SIGGRAPH 1978; Foley, van Dam, Feiner, Hughes, Computer Graphics:
// Principles and Practice (2nd ed., 1990) §13.3.4, Fig. 13.33 (RGB_To_HSV) and 13.34 (HSV_To_RGB).
//   V = max(R, G, B),  S = (max - min) / max (0 for black),  H = the hexcone hue (color/hue.h)
// H is in degrees, [0, 360); S and V in [0, 1]. A grey has no hue: H = 0 there (Foley's UNDEFINED).
#pragma once

#include <glm/glm.hpp>

namespace cgw {

glm::dvec3 rgb_to_hsv(const glm::dvec3& rgb);
glm::dvec3 hsv_to_rgb(const glm::dvec3& hsv);

}  // namespace cgw
