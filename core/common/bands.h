// Splitting an image into horizontal bands, one thread each: work(band, first_row, end_row)
// for every band, the last on the calling thread (so one band means no thread at all). The
// bands are contiguous and cover [0, height) once, whatever the count.
#pragma once

#include <algorithm>
#include <thread>
#include <vector>

namespace cgw {

template <typename Work>
void run_in_bands(int height, int bands, Work&& work) {
  bands = std::clamp(bands, 1, std::max(height, 1));
  std::vector<std::jthread> workers;
  for (int b = 0; b + 1 < bands; ++b) {
    workers.emplace_back([&work, b, height, bands] { work(b, height * b / bands, height * (b + 1) / bands); });
  }
  work(bands - 1, height * (bands - 1) / bands, height);
}

}  // namespace cgw
