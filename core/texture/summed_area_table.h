// Summed-area table (Crow 1984; course ch. 8 "求和面积表"): S(x, y) = sum of the texels in
// [0, x) x [0, y), so the sum over any rectangle is four reads:
//   sum = S(x1, y1) - S(x0, y1) - S(x1, y0) + S(x0, y0).
// Precision: with float32 sums the low bits of a small rectangle far from the origin are lost
// (a 4096^2 table of 8-bit values reaches 4e9, past float's 2^24 integer range). The exact
// table stores integer sums of 16-bit fixed-point texels in 64 bits: exact for 8-bit textures
// (code * 257) up to 8192^2 and far beyond (255 * 257 * 8192^2 < 2^41).
#pragma once

#include <cstddef>
#include <cstdint>
#include <functional>
#include <vector>

namespace cgw {

inline constexpr double kSatFixedOne = 65535.0;  // fixed-point value of linear 1.0
inline constexpr double kSatMaxValue = 256.0;    // linear values are clamped to [0, this]

template <typename Sum>
class SummedAreaTable {
 public:
  SummedAreaTable() = default;
  // value(i, j, channel) is the texel value in the units that are summed.
  SummedAreaTable(int width, int height, int channels,
                  const std::function<Sum(int, int, int)>& value);

  // Sum over texels [x0, x1) x [y0, y1) of one channel; 0 <= x0 <= x1 <= width, likewise y.
  Sum rectangle_sum(int x0, int y0, int x1, int y1, int channel) const {
    return at(x1, y1, channel) - at(x0, y1, channel) - at(x1, y0, channel) + at(x0, y0, channel);
  }
  Sum at(int x, int y, int channel) const {
    return sums_[(std::size_t(y) * std::size_t(width_ + 1) + std::size_t(x)) *
                     std::size_t(channels_) +
                 std::size_t(channel)];
  }
  int width() const { return width_; }
  int height() const { return height_; }
  std::size_t bytes() const { return sums_.size() * sizeof(Sum); }

 private:
  int width_ = 0, height_ = 0, channels_ = 0;
  std::vector<Sum> sums_;  // (width + 1) x (height + 1) x channels, first row and column 0
};

extern template class SummedAreaTable<std::uint64_t>;
extern template class SummedAreaTable<float>;

}  // namespace cgw
