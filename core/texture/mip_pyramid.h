// Building the levels of a mip-map (course ch. 8: "repeatedly filter the texture into smaller
// images until one side has a single texel"), in linear light:
//   1. level k+1 has max(1, floor(w_k / 2)) x max(1, floor(h_k / 2)) texels (OpenGL's sizes,
//      so NPOT textures work),
//   2. each side is resampled separately with the chosen kernel (2x2 box, Gaussian, Lanczos-2),
//      its footprint scaled to the size ratio, weights normalised; edges follow the wrap mode,
//   3. gamma "ignore" encodes to sRGB first and decodes after, averaging codes instead of light:
//      the classic mistake, kept as an option to show what it does (mid-grey checkers darken).
// Ripmaps (anisotropic levels) reuse the same one-axis resampler.
#pragma once

#include <cstddef>
#include <optional>
#include <string_view>
#include <vector>

#include "texture/texture.h"

namespace cgw {

enum class MipKernel { box, gauss, lanczos };
std::string_view to_string(MipKernel kernel);
std::optional<MipKernel> mip_kernel_from_string(std::string_view name);

struct MipBuildOptions {
  MipKernel kernel = MipKernel::box;
  bool gamma_correct = true;  // false: filter sRGB codes as if they were linear
};

// Level 0 is a copy of the base. A texture that carries its own levels keeps them.
std::vector<TextureLevel> build_mip_levels(const Texture& texture, const MipBuildOptions& options);

// One side of `level` resampled to `new_size` texels (axis 0: width, 1: height).
TextureLevel resample_axis(const TextureLevel& level, int axis, int new_size, MipKernel kernel,
                           WrapMode wrap);

std::size_t total_bytes(const std::vector<TextureLevel>& levels);
inline int next_level_side(int side) { return side > 1 ? side / 2 : 1; }

}  // namespace cgw
