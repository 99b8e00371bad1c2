#include "measure/counters.h"

#include <algorithm>

namespace cgw {

void CounterSet::set(std::string_view name, double value) {
  auto it = std::find_if(counters_.begin(), counters_.end(),
                         [&](const Counter& c) { return c.name == name; });
  if (it != counters_.end()) {
    it->value = value;
  } else {
    counters_.push_back({std::string(name), value});
  }
}

bool CounterSet::has(std::string_view name) const {
  return std::any_of(counters_.begin(), counters_.end(),
                     [&](const Counter& c) { return c.name == name; });
}

double CounterSet::get(std::string_view name) const {
  for (const Counter& c : counters_) {
    if (c.name == name) return c.value;
  }
  return 0.0;
}

}  // namespace cgw
