#include "io/image.h"

#include <algorithm>
#include <cmath>

namespace cgw {

std::uint8_t linear_to_srgb8(float linear) {
  const float c = std::clamp(linear, 0.0f, 1.0f);
  const float encoded = c <= 0.0031308f ? 12.92f * c : 1.055f * std::pow(c, 1.0f / 2.4f) - 0.055f;
  return static_cast<std::uint8_t>(std::lround(encoded * 255.0f));
}

Rgb8 linear_to_srgb8(const glm::vec3& linear) {
  return {linear_to_srgb8(linear.r), linear_to_srgb8(linear.g), linear_to_srgb8(linear.b)};
}

}  // namespace cgw
