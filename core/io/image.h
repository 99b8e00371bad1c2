// A plain 8-bit RGB image, row 0 at the top: what PNGs, contact sheets and heat maps are made of.
#pragma once

#include <cstdint>
#include <glm/glm.hpp>
#include <vector>

#include "color/srgb.h"

namespace cgw {

struct Rgb8 {
  std::uint8_t r = 0, g = 0, b = 0;
  friend bool operator==(const Rgb8&, const Rgb8&) = default;
};

struct Image8 {
  int width = 0;
  int height = 0;
  std::vector<Rgb8> pixels;

  Image8() = default;
  Image8(int w, int h, Rgb8 fill = {})
      : width(w), height(h), pixels(std::size_t(w) * std::size_t(h), fill) {}
  Rgb8& at(int i, int j) { return pixels[std::size_t(j) * std::size_t(width) + std::size_t(i)]; }
  const Rgb8& at(int i, int j) const {
    return pixels[std::size_t(j) * std::size_t(width) + std::size_t(i)];
  }
};

// Linear [0,1] -> 8-bit sRGB, clamped: color/srgb.h's linear_to_srgb8 on each channel.
Rgb8 linear_to_srgb8(const glm::vec3& linear);

}  // namespace cgw
