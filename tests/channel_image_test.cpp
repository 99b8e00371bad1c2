// An image seen through a colour model's channel (the window's "channels" view): each channel's
// range over the RGB cube maps to black .. white, and the names are the models' own.
#include "color/channel_image.h"

#include <gtest/gtest.h>

namespace cgw {
namespace {

Image8 one_pixel(Rgb8 c) { return Image8(1, 1, c); }

std::uint8_t grey(const Image8& image, const char* choice) {
  return channel_image(image, *channel_choice_from_string(choice)).pixels[0].r;
}

TEST(ChannelImage, PureRedIsFullySaturatedAndBrightInHsvAndHueZero) {
  const Image8 red = one_pixel({255, 0, 0});
  EXPECT_EQ(grey(red, "hsv/H"), 0);
  EXPECT_EQ(grey(red, "hsv/S"), 255);
  EXPECT_EQ(grey(red, "hsv/V"), 255);
  EXPECT_EQ(grey(red, "cmy/C"), 0);
  EXPECT_EQ(grey(red, "cmy/M"), 255);
  EXPECT_EQ(grey(one_pixel({0, 255, 255}), "hsv/H"), 128);  // cyan: 180 of 360 degrees
}

TEST(ChannelImage, LuminanceIsTheNtscWeightedSumAndGreyHasNoChroma) {
  const Image8 grey_pixel = one_pixel({128, 128, 128});
  EXPECT_EQ(grey(grey_pixel, "yiq/Y"), 128);
  EXPECT_EQ(grey(one_pixel({0, 255, 0}), "yiq/Y"), 150);  // 0.587 of 255
  // I and Q are signed: no chroma sits in the middle of their range.
  EXPECT_NEAR(grey(grey_pixel, "yiq/I"), 128, 1);
  EXPECT_NEAR(grey(grey_pixel, "yiq/Q"), 128, 1);
}

TEST(ChannelImage, ChoicesAreEveryModelsChannelsByName) {
  const std::vector<std::string> all = all_channel_choices();
  EXPECT_EQ(all.size(), 3 * color_models().size());
  for (const std::string& c : all) {
    const auto parsed = channel_choice_from_string(c);
    ASSERT_TRUE(parsed.has_value()) << c;
    EXPECT_EQ(to_string(*parsed), c);
  }
  EXPECT_FALSE(channel_choice_from_string("hsv/X").has_value());
  EXPECT_FALSE(channel_choice_from_string("lab/L").has_value());
  EXPECT_FALSE(channel_choice_from_string("hsv").has_value());
}

}  // namespace
}  // namespace cgw
