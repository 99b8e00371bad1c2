#include "gui/pane.h"

#include <algorithm>

namespace cgw::gui {

const AlgorithmEntry* Pane::entry(const std::vector<AlgorithmEntry>& algorithms) const {
  const auto it = std::find_if(algorithms.begin(), algorithms.end(),
                               [&](const AlgorithmEntry& a) { return a.name == algorithm; });
  return it == algorithms.end() ? nullptr : &*it;
}

std::string Pane::label() const {
  const std::vector<AlgorithmEntry> algorithms = family->algorithms();
  const AlgorithmEntry* e = entry(algorithms);
  return e == nullptr ? algorithm : pane_label(algorithm, options, e->options);
}

}  // namespace cgw::gui
