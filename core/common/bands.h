// Splitting an image into horizontal bands, one thread each: work(band, first_row, end_row)
// for every band, the last on the calling thread (so one band means no thread at all). The
// bands are contiguous and cover [0, height) once, whatever the count. run_on_threads is the
// same without the split, for work that hands itself out (an atomic counter of tiles).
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
    workers.emplace_back(
        [&work, b, height, bands] { work(b, height * b / bands, height * (b + 1) / bands); });
  }
  work(bands - 1, height * (bands - 1) / bands, height);
}

// work(worker) on `threads` threads, the last on the calling thread; returns when all are done.
template <typename Work>
void run_on_threads(int threads, Work&& work) {
  threads = std::max(threads, 1);
  std::vector<std::jthread> workers;
  for (int t = 0; t + 1 < threads; ++t) workers.emplace_back([&work, t] { work(t); });
  work(threads - 1);
}

}  // namespace cgw
