#include "color/channel_image.h"

#include <algorithm>
#include <cmath>

namespace cgw {

std::optional<ChannelChoice> channel_choice_from_string(std::string_view text) {
  const auto slash = text.find('/');
  if (slash == std::string_view::npos) return std::nullopt;
  const auto model = color_model_from_string(text.substr(0, slash));
  if (!model) return std::nullopt;
  const auto names = channel_names(*model);
  for (int c = 0; c < 3; ++c) {
    if (names[std::size_t(c)] == text.substr(slash + 1)) return ChannelChoice{*model, c};
  }
  return std::nullopt;
}

std::string to_string(const ChannelChoice& choice) {
  return std::string(to_string(choice.model)) + "/" +
         std::string(channel_names(choice.model)[std::size_t(choice.channel)]);
}

std::vector<std::string> all_channel_choices() {
  std::vector<std::string> out;
  for (const ColorModelInfo& m : color_models()) {
    for (int c = 0; c < 3; ++c) out.push_back(to_string(ChannelChoice{m.model, c}));
  }
  return out;
}

Image8 channel_image(const Image8& image, const ChannelChoice& choice) {
  const ChannelRange range = color_model_info(choice.model).ranges[std::size_t(choice.channel)];
  Image8 out(image.width, image.height);
  for (std::size_t k = 0; k < image.pixels.size(); ++k) {
    const Rgb8& p = image.pixels[k];
    const glm::dvec3 value = rgb_to_model(choice.model, glm::dvec3(p.r, p.g, p.b) / 255.0);
    const double t =
        std::clamp((value[choice.channel] - range.min) / (range.max - range.min), 0.0, 1.0);
    const auto grey = static_cast<std::uint8_t>(std::lround(255.0 * t));
    out.pixels[k] = {grey, grey, grey};
  }
  return out;
}

}  // namespace cgw
