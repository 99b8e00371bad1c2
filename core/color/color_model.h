// The colour models of the course (chapter 8, 颜色模型), one registry of them:
//   hardware-oriented (面向硬件): RGB (additive, CRTs), CMY (subtractive, hard copy),
//     YIQ (NTSC television: luminance plus two colour differences);
//   user-oriented (面向用户): HSV (Smith's hexcone) and HSL (his double hexcone).
// Every model converts from and back to RGB with channels in [0, 1] (device RGB: the values a
// display is sent, not linear light; color/srgb.h converts those). Each model's own file cites
// its formula. The CLI, the bench and the tests iterate color_models(); none lists them by hand.
#pragma once

#include <array>
#include <glm/glm.hpp>
#include <optional>
#include <string_view>

namespace cgw {

enum class ColorModel { rgb, cmy, yiq, hsv, hsl };

std::string_view to_string(ColorModel model);  // "rgb", "cmy", "yiq", "hsv", "hsl"
std::optional<ColorModel> color_model_from_string(std::string_view name);

// The interval a channel takes over the RGB cube (hue: [0, 360) degrees; YIQ's I and Q: plus or
// minus the sum of their row's positive coefficients).
struct ChannelRange {
  double min = 0.0;
  double max = 1.0;
};

struct ColorModelInfo {
  ColorModel model = ColorModel::rgb;
  std::array<std::string_view, 3> channels;  // user-facing names, e.g. {"H", "S", "V"}
  std::array<ChannelRange, 3> ranges;
  glm::dvec3 (*from_rgb)(const glm::dvec3& rgb) = nullptr;
  glm::dvec3 (*to_rgb)(const glm::dvec3& channels) = nullptr;
};

// Every model, in the order of the enum.
const std::array<ColorModelInfo, 5>& color_models();
const ColorModelInfo& color_model_info(ColorModel model);
std::array<std::string_view, 3> channel_names(ColorModel model);

glm::dvec3 rgb_to_model(ColorModel model, const glm::dvec3& rgb);
glm::dvec3 model_to_rgb(ColorModel model, const glm::dvec3& channels);

}  // namespace cgw
