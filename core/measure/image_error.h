// Error of a colour image against a reference, over the pixels a mask marks, in display terms:
// both images are sRGB-encoded to [0, 1] first (so one 8-bit step is 1/255 everywhere).
//   RMSE over the masked pixels and channels; PSNR = 20 log10(1 / RMSE) (infinite when equal);
//   max absolute channel error; SSIM (Wang et al. 2004) of luma, 7x7 windows centred on masked
//   pixels, C1 = (0.01)^2, C2 = (0.03)^2; the share of masked pixels within one 8-bit step.
#pragma once

#include <cstdint>
#include <glm/glm.hpp>
#include <vector>

#include "io/image.h"

namespace cgw {

struct ImageError {
  std::size_t pixels = 0;  // compared (masked)
  double rmse = 0.0;
  double psnr_db = 0.0;
  double max_error = 0.0;
  double ssim = 1.0;
  double within_one_step = 1.0;  // fraction of pixels with every channel within 1/255
};

ImageError image_error(const std::vector<glm::vec3>& linear,
                       const std::vector<glm::vec3>& reference_linear,
                       const std::vector<std::uint8_t>& mask, int width, int height);

// |error| per pixel: the largest channel's, both encoded to [0, 1] (0 where they agree).
std::vector<float> pixel_errors(const std::vector<glm::vec3>& linear,
                                const std::vector<glm::vec3>& reference_linear);

// Signed error per pixel: the luma (Rec. 709 weights, of the encoded colours, as SSIM's) of
// `linear` minus that of the reference; positive where the image is brighter.
std::vector<float> signed_luma_errors(const std::vector<glm::vec3>& linear,
                                      const std::vector<glm::vec3>& reference_linear);
// The same of two encoded images (the sizes must match; empty otherwise).
std::vector<float> signed_luma_differences(const Image8& image, const Image8& reference);

// |error| per pixel (largest channel, encoded) as a heat map, full scale at `full_scale`.
Image8 error_heat_map(const std::vector<glm::vec3>& linear,
                      const std::vector<glm::vec3>& reference_linear, int width, int height,
                      double full_scale);

Image8 encode_srgb(const std::vector<glm::vec3>& linear, int width, int height);

}  // namespace cgw
