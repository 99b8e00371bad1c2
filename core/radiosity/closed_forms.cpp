#include "radiosity/closed_forms.h"

#include <cmath>
#include <numbers>

namespace cgw {

double parallel_rectangles_form_factor(double a, double b, double c) {
  const double x = a / c, y = b / c;
  const double x2 = x * x, y2 = y * y;
  const double sx = std::sqrt(1.0 + x2), sy = std::sqrt(1.0 + y2);
  const double sum = std::log(std::sqrt((1.0 + x2) * (1.0 + y2) / (1.0 + x2 + y2))) +
                     x * sy * std::atan(x / sy) + y * sx * std::atan(y / sx) - x * std::atan(x) -
                     y * std::atan(y);
  return 2.0 / (std::numbers::pi * x * y) * sum;
}

double perpendicular_rectangles_form_factor(double l, double w, double h) {
  const double W = w / l, H = h / l;
  const double w2 = W * W, h2 = H * H, s = std::sqrt(w2 + h2);
  const double a = (1.0 + w2) * (1.0 + h2) / (1.0 + w2 + h2);
  const double b = w2 * (1.0 + w2 + h2) / ((1.0 + w2) * (w2 + h2));
  const double c = h2 * (1.0 + w2 + h2) / ((1.0 + h2) * (w2 + h2));
  // The logarithm of the product, term by term (the powers overflow for wide rectangles).
  const double log_term = std::log(a) + w2 * std::log(b) + h2 * std::log(c);
  const double sum =
      W * std::atan(1.0 / W) + H * std::atan(1.0 / H) - s * std::atan(1.0 / s) + 0.25 * log_term;
  return sum / (std::numbers::pi * W);
}

double point_to_disk_form_factor(double r, double h) { return r * r / (h * h + r * r); }

double point_to_corner_rectangle_form_factor(double a, double b, double c) {
  const double x = a / c, y = b / c;
  const double sx = std::sqrt(1.0 + x * x), sy = std::sqrt(1.0 + y * y);
  return (x / sx * std::atan(y / sx) + y / sy * std::atan(x / sy)) / (2.0 * std::numbers::pi);
}

}  // namespace cgw
