// The sRGB transfer function (IEC 61966-2-1) on floats, both ways.
#pragma once

#include <glm/glm.hpp>

namespace cgw {

float srgb_to_linear(float encoded);
float linear_to_srgb(float linear);
glm::vec4 srgb_to_linear(glm::vec4 encoded);  // alpha is linear already
glm::vec4 linear_to_srgb(glm::vec4 linear);

}  // namespace cgw
