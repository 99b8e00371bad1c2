// The registry of colour models; the formulas are in cmy.cpp, yiq.cpp, hsv.cpp and hsl.cpp.
#include "color/color_model.h"

#include "color/cmy.h"
#include "color/hsl.h"
#include "color/hsv.h"
#include "color/hue.h"
#include "color/yiq.h"

namespace cgw {
namespace {

glm::dvec3 identity(const glm::dvec3& rgb) { return rgb; }

// The largest |value| a row of the matrix gives over the RGB cube, for a row summing to 0.
constexpr double positive_sum(const std::array<double, 3>& row) {
  double s = 0.0;
  for (double c : row) s += c > 0.0 ? c : 0.0;
  return s;
}

constexpr ChannelRange kUnit{.min = 0.0, .max = 1.0};
constexpr ChannelRange kHue{.min = 0.0, .max = kHueTurn};
constexpr ChannelRange kInPhase{.min = -positive_sum(kRgbToYiq[1]),
                                .max = positive_sum(kRgbToYiq[1])};
constexpr ChannelRange kQuadrature{.min = -positive_sum(kRgbToYiq[2]),
                                   .max = positive_sum(kRgbToYiq[2])};

const std::array<ColorModelInfo, 5> kModels = {{
    {.model = ColorModel::rgb,
     .channels = {"R", "G", "B"},
     .ranges = {kUnit, kUnit, kUnit},
     .from_rgb = identity,
     .to_rgb = identity},
    {.model = ColorModel::cmy,
     .channels = {"C", "M", "Y"},
     .ranges = {kUnit, kUnit, kUnit},
     .from_rgb = rgb_to_cmy,
     .to_rgb = cmy_to_rgb},
    {.model = ColorModel::yiq,
     .channels = {"Y", "I", "Q"},
     .ranges = {kUnit, kInPhase, kQuadrature},
     .from_rgb = rgb_to_yiq,
     .to_rgb = yiq_to_rgb},
    {.model = ColorModel::hsv,
     .channels = {"H", "S", "V"},
     .ranges = {kHue, kUnit, kUnit},
     .from_rgb = rgb_to_hsv,
     .to_rgb = hsv_to_rgb},
    {.model = ColorModel::hsl,
     .channels = {"H", "S", "L"},
     .ranges = {kHue, kUnit, kUnit},
     .from_rgb = rgb_to_hsl,
     .to_rgb = hsl_to_rgb},
}};

}  // namespace

std::string_view to_string(ColorModel model) {
  switch (model) {
    case ColorModel::rgb:
      return "rgb";
    case ColorModel::cmy:
      return "cmy";
    case ColorModel::yiq:
      return "yiq";
    case ColorModel::hsv:
      return "hsv";
    case ColorModel::hsl:
      return "hsl";
  }
  return "?";
}

std::optional<ColorModel> color_model_from_string(std::string_view name) {
  for (const ColorModelInfo& info : kModels) {
    if (to_string(info.model) == name) return info.model;
  }
  return std::nullopt;
}

const std::array<ColorModelInfo, 5>& color_models() { return kModels; }

const ColorModelInfo& color_model_info(ColorModel model) {
  return kModels[static_cast<std::size_t>(model)];
}

std::array<std::string_view, 3> channel_names(ColorModel model) {
  return color_model_info(model).channels;
}

glm::dvec3 rgb_to_model(ColorModel model, const glm::dvec3& rgb) {
  return color_model_info(model).from_rgb(rgb);
}

glm::dvec3 model_to_rgb(ColorModel model, const glm::dvec3& channels) {
  return color_model_info(model).to_rgb(channels);
}

}  // namespace cgw
