// The sRGB transfer function, IEC 61966-2-1:1999 §5.2 (encoding) and §5.3 (decoding), on floats:
//   encode: 12.92 L for L <= 0.0031308, else 1.055 L^(1/2.4) - 0.055
//   decode: C / 12.92 for C <= 0.04045, else ((C + 0.055) / 1.055)^2.4
// The one copy of it: textures decode with it when they load, images encode with it when they
// are written (io/image.h's Rgb8 form calls the 8-bit one here per channel).
#pragma once

#include <cstdint>
#include <glm/glm.hpp>

namespace cgw {

float srgb_to_linear(float encoded);
float linear_to_srgb(float linear);           // 0 for linear <= 0; not clamped above 1
glm::vec4 srgb_to_linear(glm::vec4 encoded);  // alpha is linear already
glm::vec4 linear_to_srgb(glm::vec4 linear);
// Linear clamped to [0, 1], encoded, rounded to the nearest of the 256 codes.
std::uint8_t linear_to_srgb8(float linear);

}  // namespace cgw
