// An image seen through a colour model: one channel of each pixel (its device RGB, the 8-bit
// values, converted by color_model.h) as a grey level, the channel's range over the RGB cube
// mapped to black .. white. How the course's HSV or YIQ picture of an image is shown.
#pragma once

#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "color/color_model.h"
#include "io/image.h"

namespace cgw {

struct ChannelChoice {
  ColorModel model = ColorModel::hsv;
  int channel = 0;  // 0, 1, 2 in the model's order (H, S, V)
};

// "hsv/S", "yiq/I", "rgb/G": the model's name and one of its channel names.
std::optional<ChannelChoice> channel_choice_from_string(std::string_view text);
std::string to_string(const ChannelChoice& choice);
// Every model's every channel, in registry order ("rgb/R" ... "hsl/L").
std::vector<std::string> all_channel_choices();

Image8 channel_image(const Image8& image, const ChannelChoice& choice);

}  // namespace cgw
