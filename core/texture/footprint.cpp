#include "texture/footprint.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace cgw {

TexelAxes texel_axes(const Footprint& f, int width, int height) {
  const glm::dvec2 scale(width, height);
  return {f.duv_dx * scale, f.duv_dy * scale};
}

double unclamped_lod(const Footprint& f, int width, int height) {
  const TexelAxes a = texel_axes(f, width, height);
  const double rho = std::max(glm::length(a.x), glm::length(a.y));
  return rho > 0.0 ? std::log2(rho) : -std::numeric_limits<double>::infinity();
}

double piecewise_linear_lod(const Footprint& f, int width, int height) {
  const TexelAxes a = texel_axes(f, width, height);
  const double rho2 = std::max(glm::dot(a.x, a.x), glm::dot(a.y, a.y));
  if (!(rho2 > 0.0)) return -std::numeric_limits<double>::infinity();
  int e = 0;
  const double m = 2.0 * std::frexp(rho2, &e);  // rho2 = m 2^(e-1), m in [1, 2)
  return 0.5 * ((e - 1) + (m - 1.0));
}

double clamp_lod(double lambda_base, const LodOptions& options) {
  return std::clamp(lambda_base + options.bias, options.min_lod, options.max_lod);
}

LevelChoice nearest_level(double lambda, int last_level) {
  if (lambda <= 0.5) return {0, 0, 0.0f};
  const int d = static_cast<int>(std::ceil(lambda + 0.5)) - 1;
  const int level = std::min(d, last_level);
  return {level, level, 0.0f};
}

LevelChoice linear_levels(double lambda, int last_level) {
  if (lambda <= 0.0) return {0, 0, 0.0f};
  if (lambda >= last_level) return {last_level, last_level, 0.0f};
  const int d1 = static_cast<int>(std::floor(lambda));
  return {d1, d1 + 1, static_cast<float>(lambda - d1)};
}

}  // namespace cgw
