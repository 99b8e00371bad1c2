#include "measure/image_error.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include "measure/visualize.h"

namespace cgw {
namespace {

constexpr int kSsimRadius = 3;  // 7x7 windows
constexpr double kC1 = 0.01 * 0.01, kC2 = 0.03 * 0.03;
constexpr double kOneStep = 1.0 / 255.0;

glm::dvec3 encoded(const glm::vec3& linear) {
  const Rgb8 c = linear_to_srgb8(linear);
  // Through 8 bits, as the images are written and as GL's framebuffer holds them.
  return glm::dvec3(c.r, c.g, c.b) / 255.0;
}

double luma(const glm::dvec3& c) { return 0.2126 * c.r + 0.7152 * c.g + 0.0722 * c.b; }

}  // namespace

ImageError image_error(const std::vector<glm::vec3>& linear,
                       const std::vector<glm::vec3>& reference,
                       const std::vector<std::uint8_t>& mask, int width, int height) {
  ImageError e;
  const std::size_t n = std::size_t(width) * std::size_t(height);
  std::vector<double> ya(n), yb(n);
  double sq = 0.0;
  std::size_t close = 0;
  for (std::size_t k = 0; k < n; ++k) {
    const glm::dvec3 a = encoded(linear[k]), b = encoded(reference[k]);
    ya[k] = luma(a);
    yb[k] = luma(b);
    if (!mask[k]) continue;
    const glm::dvec3 d = glm::abs(a - b);
    sq += glm::dot(d, d);
    const double m = std::max({d.r, d.g, d.b});
    e.max_error = std::max(e.max_error, m);
    if (m <= kOneStep + 1e-9) ++close;
    ++e.pixels;
  }
  if (e.pixels == 0) return e;
  e.rmse = std::sqrt(sq / (3.0 * static_cast<double>(e.pixels)));
  e.psnr_db =
      e.rmse > 0 ? 20.0 * std::log10(1.0 / e.rmse) : std::numeric_limits<double>::infinity();
  e.within_one_step = static_cast<double>(close) / static_cast<double>(e.pixels);

  // SSIM, Z. Wang, A. C. Bovik, H. R. Sheikh, E. P. Simoncelli, "Image quality assessment: from
  // error visibility to structural similarity", IEEE Trans. Image Processing 13(4), 2004, eq. 13:
  //   SSIM(a, b) = (2 mu_a mu_b + C1)(2 sigma_ab + C2) / ((mu_a^2 + mu_b^2 + C1)(sigma_a^2 +
  //   sigma_b^2 + C2)),  C1 = (K1 L)^2, C2 = (K2 L)^2, K1 = 0.01, K2 = 0.03, L = 1 (the range),
  // with means, variances and covariance over a uniform window around each masked pixel (the
  // paper's sliding-window form; 7x7 so that it centres on the pixel, cut at the image's edge),
  // averaged over the masked pixels (the paper's mean SSIM).
  double ssim_sum = 0.0;
  for (int j = 0; j < height; ++j) {
    for (int i = 0; i < width; ++i) {
      if (!mask[std::size_t(j) * std::size_t(width) + std::size_t(i)]) continue;
      double ma = 0, mb = 0, vaa = 0, vbb = 0, vab = 0;
      int count = 0;
      for (int y = std::max(0, j - kSsimRadius); y <= std::min(height - 1, j + kSsimRadius); ++y) {
        for (int x = std::max(0, i - kSsimRadius); x <= std::min(width - 1, i + kSsimRadius); ++x) {
          const std::size_t k = std::size_t(y) * std::size_t(width) + std::size_t(x);
          ma += ya[k], mb += yb[k], vaa += ya[k] * ya[k], vbb += yb[k] * yb[k],
              vab += ya[k] * yb[k];
          ++count;
        }
      }
      ma /= count, mb /= count;
      vaa = vaa / count - ma * ma, vbb = vbb / count - mb * mb, vab = vab / count - ma * mb;
      ssim_sum +=
          ((2 * ma * mb + kC1) * (2 * vab + kC2)) / ((ma * ma + mb * mb + kC1) * (vaa + vbb + kC2));
    }
  }
  e.ssim = ssim_sum / static_cast<double>(e.pixels);
  return e;
}

std::vector<float> pixel_errors(const std::vector<glm::vec3>& linear,
                                const std::vector<glm::vec3>& reference) {
  std::vector<float> out(std::min(linear.size(), reference.size()), 0.0f);
  for (std::size_t k = 0; k < out.size(); ++k) {
    const glm::dvec3 d = glm::abs(encoded(linear[k]) - encoded(reference[k]));
    out[k] = static_cast<float>(std::max({d.r, d.g, d.b}));
  }
  return out;
}

std::vector<float> signed_luma_errors(const std::vector<glm::vec3>& linear,
                                      const std::vector<glm::vec3>& reference) {
  std::vector<float> out(std::min(linear.size(), reference.size()), 0.0f);
  for (std::size_t k = 0; k < out.size(); ++k)
    out[k] = static_cast<float>(luma(encoded(linear[k])) - luma(encoded(reference[k])));
  return out;
}

std::vector<float> signed_luma_differences(const Image8& image, const Image8& reference) {
  if (image.width != reference.width || image.height != reference.height) return {};
  std::vector<float> out(image.pixels.size(), 0.0f);
  const auto y = [](const Rgb8& c) { return luma(glm::dvec3(c.r, c.g, c.b) / 255.0); };
  for (std::size_t k = 0; k < out.size(); ++k)
    out[k] = static_cast<float>(y(image.pixels[k]) - y(reference.pixels[k]));
  return out;
}

Image8 error_heat_map(const std::vector<glm::vec3>& linear, const std::vector<glm::vec3>& reference,
                      int width, int height, double full_scale) {
  Image8 out(width, height);
  const std::vector<float> errors = pixel_errors(linear, reference);
  for (std::size_t k = 0; k < out.pixels.size() && k < errors.size(); ++k) {
    const double m = errors[k];
    out.pixels[k] = m > 0 ? heat_color(std::min(1.0, m / full_scale)) : Rgb8{};
  }
  return out;
}

Image8 encode_srgb(const std::vector<glm::vec3>& linear, int width, int height) {
  Image8 out(width, height);
  for (std::size_t k = 0; k < out.pixels.size(); ++k) out.pixels[k] = linear_to_srgb8(linear[k]);
  return out;
}

}  // namespace cgw
