#include "texture/mip_pyramid.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <numbers>
#include <utility>

#include "color/srgb.h"
#include "texture/wrap.h"

namespace cgw {
namespace {

constexpr std::array<std::pair<MipKernel, std::string_view>, 3> kKernelNames = {
    {{MipKernel::box, "box"}, {MipKernel::gauss, "gauss"}, {MipKernel::lanczos, "lanczos"}}};

// Kernel half-widths and shape, in units of destination texels.
constexpr double kGaussSigma = 0.5;
constexpr double kGaussRadius = 2.0;
constexpr double kLanczosA = 2.0;

double sinc(double x) {
  if (std::abs(x) < 1e-9) return 1.0;
  const double px = std::numbers::pi * x;
  return std::sin(px) / px;
}

// Weight of the source texel [k, k+1] for a destination texel centred at c (source units),
// `scale` source texels per destination texel.
double kernel_weight(MipKernel kernel, double k, double c, double scale) {
  if (kernel == MipKernel::box) {
    const double lo = std::max(k, c - scale / 2), hi = std::min(k + 1.0, c + scale / 2);
    return std::max(0.0, hi - lo);
  }
  const double t = (k + 0.5 - c) / scale;
  if (kernel == MipKernel::gauss) {
    return std::abs(t) < kGaussRadius ? std::exp(-t * t / (2 * kGaussSigma * kGaussSigma)) : 0.0;
  }
  return std::abs(t) < kLanczosA ? sinc(t) * sinc(t / kLanczosA) : 0.0;
}

double kernel_radius(MipKernel kernel, double scale) {
  const double r = kernel == MipKernel::box     ? 0.5
                   : kernel == MipKernel::gauss ? kGaussRadius
                                                : kLanczosA;
  return r * std::max(scale, 1.0) + 1.0;
}

struct Tap {
  int index;
  float weight;
};

// The normalised taps of each destination texel, computed once per axis.
std::vector<std::vector<Tap>> axis_taps(int old_size, int new_size, MipKernel kernel,
                                        WrapMode wrap) {
  const double scale = static_cast<double>(old_size) / new_size;
  // Border colour has no place in a pyramid: edges then behave as clamp-to-edge.
  const WrapMode edge = wrap == WrapMode::clamp_to_border ? WrapMode::clamp_to_edge : wrap;
  std::vector<std::vector<Tap>> taps(static_cast<std::size_t>(new_size));
  for (int x = 0; x < new_size; ++x) {
    const double c = (x + 0.5) * scale;
    const double r = kernel_radius(kernel, scale);
    double sum = 0.0;
    std::vector<std::pair<int, double>> raw;
    for (int k = static_cast<int>(std::floor(c - r)); k <= static_cast<int>(std::ceil(c + r));
         ++k) {
      const double w = kernel_weight(kernel, k, c, scale);
      if (w == 0.0) continue;
      raw.emplace_back(wrap_texel(k, old_size, edge), w);
      sum += w;
    }
    for (const auto& [index, w] : raw) {
      taps[static_cast<std::size_t>(x)].push_back({index, static_cast<float>(w / sum)});
    }
  }
  return taps;
}

}  // namespace

std::string_view to_string(MipKernel kernel) {
  for (const auto& [k, name] : kKernelNames) {
    if (k == kernel) return name;
  }
  return "?";
}

std::optional<MipKernel> mip_kernel_from_string(std::string_view name) {
  for (const auto& [k, n] : kKernelNames) {
    if (n == name) return k;
  }
  return std::nullopt;
}

TextureLevel resample_axis(const TextureLevel& level, int axis, int new_size, MipKernel kernel,
                           WrapMode wrap) {
  const int old_size = axis == 0 ? level.width : level.height;
  const auto taps = axis_taps(old_size, new_size, kernel, wrap);
  TextureLevel out(axis == 0 ? new_size : level.width, axis == 0 ? level.height : new_size);
  for (int j = 0; j < out.height; ++j) {
    for (int i = 0; i < out.width; ++i) {
      glm::vec4 sum(0.0f);
      for (const Tap& t : taps[static_cast<std::size_t>(axis == 0 ? i : j)]) {
        sum += t.weight * (axis == 0 ? level.at(t.index, j) : level.at(i, t.index));
      }
      out.at(i, j) = glm::max(sum, glm::vec4(0.0f));  // Lanczos lobes must not make light negative
    }
  }
  return out;
}

std::vector<TextureLevel> build_mip_levels(const Texture& texture, const MipBuildOptions& options) {
  if (texture.levels_given()) return texture.levels;
  std::vector<TextureLevel> levels{texture.base()};
  const auto encode = [](TextureLevel level) {
    for (glm::vec4& t : level.texels) t = linear_to_srgb(t);
    return level;
  };
  TextureLevel current = options.gamma_correct ? texture.base() : encode(texture.base());
  while (current.width > 1 || current.height > 1) {
    current = resample_axis(current, 0, next_level_side(current.width), options.kernel,
                            texture.sampling.wrap_s);
    current = resample_axis(current, 1, next_level_side(current.height), options.kernel,
                            texture.sampling.wrap_t);
    TextureLevel stored = current;
    if (!options.gamma_correct) {
      for (glm::vec4& t : stored.texels) t = srgb_to_linear(t);
    }
    levels.push_back(std::move(stored));
  }
  return levels;
}

std::size_t total_bytes(const std::vector<TextureLevel>& levels) {
  std::size_t bytes = 0;
  for (const TextureLevel& l : levels) bytes += l.bytes();
  return bytes;
}

}  // namespace cgw
