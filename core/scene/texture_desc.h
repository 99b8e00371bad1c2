// Textures as a scene file describes them: where the texels come from (an image file or a
// procedural pattern) and how they are addressed (wrap modes, border colour). core/texture turns
// a description into texels; the scene only holds the description.
#pragma once

#include <cstddef>
#include <cstdint>
#include <filesystem>
#include <glm/glm.hpp>
#include <optional>
#include <string>
#include <string_view>

namespace cgw {

// Texel addressing outside [0, size), OpenGL 4.6 section 8.14.2 / Vulkan "Wrapping Operation".
enum class WrapMode { repeat, mirrored_repeat, clamp_to_edge, clamp_to_border };
std::string_view to_string(WrapMode mode);
std::optional<WrapMode> wrap_mode_from_string(std::string_view name);

// How the stored values are to be read: 8-bit sRGB codes (decoded to linear) or linear values.
enum class TextureColorSpace { srgb, linear };
std::string_view to_string(TextureColorSpace space);
std::optional<TextureColorSpace> color_space_from_string(std::string_view name);

enum class ProceduralKind { none, checker, grid, zone_plate, text, mip_levels };
std::string_view to_string(ProceduralKind kind);
std::optional<ProceduralKind> procedural_from_string(std::string_view name);

struct TextureSampling {
  WrapMode wrap_s = WrapMode::repeat;
  WrapMode wrap_t = WrapMode::repeat;
  glm::vec4 border{0.0f, 0.0f, 0.0f, 1.0f};  // linear RGBA, for clamp_to_border
};

struct TextureDesc {
  std::string name;            // polygons refer to it by this name
  std::string origin;          // "textures[2]", for messages
  std::filesystem::path file;  // image file (resolved), or empty for a procedural one
  ProceduralKind procedural = ProceduralKind::none;
  int width = 256, height = 256;  // size in texels: procedural, or the file's (from its header)
  int cells = 8;                  // checker squares / grid cells / text lines per side
  glm::vec3 color_a{1.0f};        // procedural foreground and background, linear RGB
  glm::vec3 color_b{0.0f};
  float alpha_a = 1.0f, alpha_b = 1.0f;  // procedural foreground and background alpha (cut-outs)
  std::optional<TextureColorSpace> color_space;  // files: default from the format
  TextureSampling sampling;
};

// Texels are held as linear RGBA floats.
inline constexpr std::size_t kBytesPerTexel = 4 * sizeof(float);
inline std::uint64_t texel_count(const TextureDesc& t) {
  return std::uint64_t(t.width) * std::uint64_t(t.height);
}

// How a polygon applies its texture colour T to its own colour C (course ch. 8, "Combine").
enum class TextureCombine { replace, decal, modulate };
std::string_view to_string(TextureCombine combine);
std::optional<TextureCombine> combine_from_string(std::string_view name);

}  // namespace cgw
