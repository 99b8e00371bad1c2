#include "texture/srgb.h"

#include <cmath>

namespace cgw {

float srgb_to_linear(float c) {
  return c <= 0.04045f ? c / 12.92f : std::pow((c + 0.055f) / 1.055f, 2.4f);
}

float linear_to_srgb(float l) {
  if (l <= 0.0f) return 0.0f;
  return l <= 0.0031308f ? 12.92f * l : 1.055f * std::pow(l, 1.0f / 2.4f) - 0.055f;
}

glm::vec4 srgb_to_linear(glm::vec4 c) {
  return {srgb_to_linear(c.r), srgb_to_linear(c.g), srgb_to_linear(c.b), c.a};
}

glm::vec4 linear_to_srgb(glm::vec4 l) {
  return {linear_to_srgb(l.r), linear_to_srgb(l.g), linear_to_srgb(l.b), l.a};
}

}  // namespace cgw
