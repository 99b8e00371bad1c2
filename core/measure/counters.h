// Counters of one run, by stable hierarchical name ("visibility/depth_tests"). The names are
// part of the CLI's contract: the JSON dump, the contact sheet and the GUI panel all read them
// from here. Algorithms count into plain local integers in their hot loops and publish once.
#pragma once

#include <string>
#include <string_view>
#include <vector>

namespace cgw {

struct Counter {
  std::string name;
  double value = 0.0;
};

class CounterSet {
 public:
  void set(std::string_view name, double value);  // adds the counter or overwrites it
  bool has(std::string_view name) const;
  double get(std::string_view name) const;  // 0 when absent
  const std::vector<Counter>& all() const { return counters_; }

 private:
  std::vector<Counter> counters_;  // in the order they were first set
};

}  // namespace cgw
