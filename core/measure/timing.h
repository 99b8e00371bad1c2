#pragma once

#include <vector>

namespace cgw {

struct TimingStats {
  double median_ms = 0.0;
  double min_ms = 0.0;
  double max_ms = 0.0;
  int repeat = 0;
};

// Median, min and max of the samples (milliseconds). Empty input gives zeros.
TimingStats summarize_times(std::vector<double> samples_ms);

}  // namespace cgw
