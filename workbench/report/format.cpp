#include "report/format.h"

#include <cmath>
#include <cstdio>

namespace cgw {

std::string format_value(double value) {
  char buf[64];
  if (std::isfinite(value) && value == std::floor(value) && std::fabs(value) < 1e15) {
    std::snprintf(buf, sizeof buf, "%.0f", value);
  } else {
    std::snprintf(buf, sizeof buf, "%.3f", value);
  }
  return buf;
}

std::string format_ms(double ms) {
  char buf[64];
  std::snprintf(buf, sizeof buf, ms < 10.0 ? "%.3f" : "%.1f", ms);
  return buf;
}

std::string short_counter_name(const std::string& name) {
  const auto slash = name.find('/');
  return slash == std::string::npos ? name : name.substr(slash + 1);
}

}  // namespace cgw
