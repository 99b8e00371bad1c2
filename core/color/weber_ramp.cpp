// Weber's law and the levels it gives: Foley et al. (2nd ed.) §13.1.1; the course, chapter 8.
#include "color/weber_ramp.h"

#include <cmath>

namespace cgw {

std::vector<double> weber_levels(int n, double y0) {
  std::vector<double> y;
  for (int i = 0; i <= n; ++i) y.push_back(std::pow(y0, static_cast<double>(n - i) / n));
  return y;
}

std::vector<double> linear_levels(int n, double y0) {
  std::vector<double> y;
  for (int i = 0; i <= n; ++i) y.push_back(y0 + (1.0 - y0) * i / n);
  return y;
}

}  // namespace cgw
