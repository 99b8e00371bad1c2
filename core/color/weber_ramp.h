// Grey levels for a monochrome display (单色模型), after Weber's law: the perceived brightness
// (明度) C changes by dC = a dY / Y, so C = a log Y + c, and levels that look equally spaced have
// equal ratios of luminance (亮度), not equal differences. With n + 1 levels from the darkest
// displayable intensity Y0 to 1 (the course's formula; Foley et al., 2nd ed., §13.1.1):
//   Y_i = Y0^((n - i) / n),  i = 0..n:  Y_0 = Y0, Y_n = 1, Y_(i+1) / Y_i = Y0^(-1/n)
// The linear ramp beside it spaces the same n + 1 levels by equal differences, for comparison.
#pragma once

#include <vector>

namespace cgw {

inline constexpr int kDefaultWeberLevels = 16;
// Y0: the darkest intensity a display shows, as a fraction of its brightest (Foley et al. give
// 0.005 to 0.025 for CRTs); 0.02 is a typical one.
inline constexpr double kDefaultDarkestIntensity = 0.02;

std::vector<double> weber_levels(int n, double y0);   // n + 1 values, Y_i = Y0^((n-i)/n)
std::vector<double> linear_levels(int n, double y0);  // n + 1 values, Y_i = Y0 + (1 - Y0) i / n

}  // namespace cgw
