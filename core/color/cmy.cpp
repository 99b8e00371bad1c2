// Foley et al. (2nd ed.) §13.3.2: CMY is white minus RGB, and RGB is white minus CMY.
#include "color/cmy.h"

namespace cgw {

glm::dvec3 rgb_to_cmy(const glm::dvec3& rgb) { return glm::dvec3(1.0) - rgb; }

glm::dvec3 cmy_to_rgb(const glm::dvec3& cmy) { return glm::dvec3(1.0) - cmy; }

}  // namespace cgw
