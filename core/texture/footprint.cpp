#include "texture/footprint.h"

namespace cgw {

double piecewise_linear_lod(const Footprint& f, int width, int height) {
  const TexelAxes a = texel_axes(f, width, height);
  const double rho2 = std::max(glm::dot(a.x, a.x), glm::dot(a.y, a.y));
  if (!(rho2 > 0.0)) return -std::numeric_limits<double>::infinity();
  int e = 0;
  const double m = 2.0 * std::frexp(rho2, &e);  // rho2 = m 2^(e-1), m in [1, 2)
  return 0.5 * ((e - 1) + (m - 1.0));
}

}  // namespace cgw
