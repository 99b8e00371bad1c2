// The visibility family's registry. The CLI, the bench, the GUI and the tests iterate it; none
// of them lists algorithms by hand. Core algorithms are registered in registry.cpp (one line
// each); the workbench adds its GL peer from outside with add().
#pragma once

#include <memory>
#include <string_view>
#include <vector>

#include "visibility/visibility_algorithm.h"

namespace cgw {

class VisibilityRegistry {
 public:
  static VisibilityRegistry& instance();

  void add(VisibilityAlgorithmInfo info);
  const std::vector<VisibilityAlgorithmInfo>& all() const { return algorithms_; }
  const VisibilityAlgorithmInfo* find(std::string_view name) const;
  // Throws UsageError naming the valid algorithms.
  const VisibilityAlgorithmInfo& get(std::string_view name) const;
  const VisibilityAlgorithmInfo& reference() const;
  std::vector<std::string> names() const;

 private:
  VisibilityRegistry();
  std::vector<VisibilityAlgorithmInfo> algorithms_;
};

// The options every visibility algorithm has; run_visibility() applies them.
const OptionSpec& cull_option();

// One factory per algorithm file.
VisibilityAlgorithmInfo zbuffer_info();
VisibilityAlgorithmInfo raycast_info();
VisibilityAlgorithmInfo raycast_kdtree_info();
VisibilityAlgorithmInfo scanline_zbuffer_info();
VisibilityAlgorithmInfo scanline_info();
VisibilityAlgorithmInfo painter_info();
VisibilityAlgorithmInfo warnock_info();

}  // namespace cgw
