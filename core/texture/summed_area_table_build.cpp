#include <algorithm>

#include "texture/summed_area_table.h"

namespace cgw {

template <typename Sum>
SummedAreaTable<Sum>::SummedAreaTable(int width, int height, int channels,
                                      const std::function<Sum(int, int, int)>& value)
    : width_(width),
      height_(height),
      channels_(channels),
      sums_(std::size_t(width + 1) * std::size_t(height + 1) * std::size_t(channels), Sum(0)) {
  const std::size_t row = std::size_t(width + 1) * std::size_t(channels);
  std::vector<Sum> run(static_cast<std::size_t>(channels));
  for (int y = 1; y <= height; ++y) {
    std::fill(run.begin(), run.end(), Sum(0));
    for (int x = 1; x <= width; ++x) {
      for (int c = 0; c < channels; ++c) {
        // S(x, y) = S(x, y - 1) + sum of row y - 1 up to x: one pass, one add per entry.
        run[std::size_t(c)] += value(x - 1, y - 1, c);
        const std::size_t k =
            std::size_t(y) * row + std::size_t(x) * std::size_t(channels) + std::size_t(c);
        sums_[k] = sums_[k - row] + run[std::size_t(c)];
      }
    }
  }
}

template class SummedAreaTable<std::uint64_t>;
template class SummedAreaTable<float>;

}  // namespace cgw
