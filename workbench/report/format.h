#pragma once

#include <string>

namespace cgw {

// Counter values for people: integers as integers, others with 3 decimals.
std::string format_value(double value);
// A millisecond time with a sensible number of decimals.
std::string format_ms(double ms);
// The counter's name without its family prefix ("visibility/windows/level_2" -> "windows/level_2").
std::string short_counter_name(const std::string& name);

}  // namespace cgw
