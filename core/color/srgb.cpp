// IEC 61966-2-1:1999 §5.2-5.3; the constants are the standard's, not fitted here.
#include "color/srgb.h"

#include <algorithm>
#include <cmath>

namespace cgw {
namespace {

constexpr float kDecodeThreshold = 0.04045f;    // encoded value where the curve turns linear
constexpr float kEncodeThreshold = 0.0031308f;  // the same point in linear light
constexpr float kLinearSlope = 12.92f;
constexpr float kScale = 1.055f;
constexpr float kOffset = 0.055f;
constexpr float kGamma = 2.4f;
constexpr float kCodes = 255.0f;

}  // namespace

float srgb_to_linear(float c) {
  return c <= kDecodeThreshold ? c / kLinearSlope : std::pow((c + kOffset) / kScale, kGamma);
}

float linear_to_srgb(float l) {
  if (l <= 0.0f) return 0.0f;
  return l <= kEncodeThreshold ? kLinearSlope * l : kScale * std::pow(l, 1.0f / kGamma) - kOffset;
}

glm::vec4 srgb_to_linear(glm::vec4 c) {
  return {srgb_to_linear(c.r), srgb_to_linear(c.g), srgb_to_linear(c.b), c.a};
}

glm::vec4 linear_to_srgb(glm::vec4 l) {
  return {linear_to_srgb(l.r), linear_to_srgb(l.g), linear_to_srgb(l.b), l.a};
}

std::uint8_t linear_to_srgb8(float linear) {
  const float encoded = linear_to_srgb(std::clamp(linear, 0.0f, 1.0f));
  return static_cast<std::uint8_t>(std::lround(encoded * kCodes));
}

}  // namespace cgw
