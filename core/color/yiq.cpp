// Foley et al. (2nd ed.) §13.3.3: YIQ = M RGB with the NTSC matrix M; RGB = M^-1 YIQ.
#include "color/yiq.h"

namespace cgw {
namespace {

glm::dvec3 multiply(const Matrix3& m, const glm::dvec3& v) {
  return {m[0][0] * v.x + m[0][1] * v.y + m[0][2] * v.z,
          m[1][0] * v.x + m[1][1] * v.y + m[1][2] * v.z,
          m[2][0] * v.x + m[2][1] * v.y + m[2][2] * v.z};
}

}  // namespace

glm::dvec3 rgb_to_yiq(const glm::dvec3& rgb) { return multiply(kRgbToYiq, rgb); }

glm::dvec3 yiq_to_rgb(const glm::dvec3& yiq) { return multiply(kYiqToRgb, yiq); }

}  // namespace cgw
