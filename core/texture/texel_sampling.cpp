#include "texture/texel_sampling.h"

#include <cmath>

#include "texture/wrap.h"

namespace cgw {

glm::vec4 fetch_texel(const TextureLevel& level, const TextureSampling& sampling, int i, int j,
                      FetchCount& count) {
  ++count.texels;
  const int wi = wrap_texel(i, level.width, sampling.wrap_s);
  const int wj = wrap_texel(j, level.height, sampling.wrap_t);
  if (wi == kBorderTexel || wj == kBorderTexel) return sampling.border;
  return level.at(wi, wj);
}

namespace {
// floor() of a coordinate that may be far outside the texture, kept inside int range: beyond
// 2^30 texels every wrap mode has long since settled (repeat's phase is lost in the double).
int floor_to_int(double x) {
  constexpr double kLimit = 1073741824.0;
  return static_cast<int>(std::floor(std::fmax(-kLimit, std::fmin(kLimit, x))));
}
}  // namespace

glm::vec4 sample_nearest(const TextureLevel& level, const TextureSampling& sampling, glm::dvec2 uv,
                         FetchCount& count) {
  return fetch_texel(level, sampling, floor_to_int(uv.x * level.width),
                     floor_to_int(uv.y * level.height), count);
}

glm::vec4 sample_bilinear(const TextureLevel& level, const TextureSampling& sampling,
                          glm::dvec2 uv, FetchCount& count) {
  const double x = uv.x * level.width - 0.5;
  const double y = uv.y * level.height - 0.5;
  const int i0 = floor_to_int(x);
  const int j0 = floor_to_int(y);
  const float a = static_cast<float>(x - std::floor(x));
  const float b = static_cast<float>(y - std::floor(y));
  const glm::vec4 t00 = fetch_texel(level, sampling, i0, j0, count);
  const glm::vec4 t10 = fetch_texel(level, sampling, i0 + 1, j0, count);
  const glm::vec4 t01 = fetch_texel(level, sampling, i0, j0 + 1, count);
  const glm::vec4 t11 = fetch_texel(level, sampling, i0 + 1, j0 + 1, count);
  return (1.0f - a) * (1.0f - b) * t00 + a * (1.0f - b) * t10 + (1.0f - a) * b * t01 + a * b * t11;
}

}  // namespace cgw
