#include "measure/timing.h"

#include <algorithm>

namespace cgw {

TimingStats summarize_times(std::vector<double> samples_ms) {
  TimingStats t;
  t.repeat = static_cast<int>(samples_ms.size());
  if (samples_ms.empty()) return t;
  std::sort(samples_ms.begin(), samples_ms.end());
  const std::size_t n = samples_ms.size();
  t.min_ms = samples_ms.front();
  t.max_ms = samples_ms.back();
  t.median_ms = n % 2 == 1 ? samples_ms[n / 2] : 0.5 * (samples_ms[n / 2 - 1] + samples_ms[n / 2]);
  return t;
}

}  // namespace cgw
