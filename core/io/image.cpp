#include "io/image.h"

namespace cgw {

Rgb8 linear_to_srgb8(const glm::vec3& linear) {
  return {linear_to_srgb8(linear.r), linear_to_srgb8(linear.g), linear_to_srgb8(linear.b)};
}

}  // namespace cgw
