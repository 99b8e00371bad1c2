// The visibility family's registry. The CLI, the bench, the GUI and the tests iterate it; none
// of them lists algorithms by hand. Core algorithms are registered in registry.cpp (one line
// each); the workbench adds its GL peer from outside with add().
#pragma once

#include <memory>
#include <string_view>
#include <vector>

#include "family/choice.h"
#include "family/registry.h"
#include "visibility/visibility_algorithm.h"

namespace cgw {

// An instance of the one family machinery (family/registry.h); instance() is defined in
// registry.cpp. Culling is not an option of the algorithms but the stage ahead of them
// (frame/cull_stage.h), which run_visibility() applies.
using VisibilityRegistry = Registry<VisibilityAlgorithmInfo>;

// One "NAME[:OPTION=VALUE...]" choice, checked against the registry; a "cull" option is the cull
// stage written into the choice: it is taken out into `cull` ("none" when absent).
Choice parse_visibility_choice(const std::string& text, std::string& cull);

// One factory per algorithm file.
VisibilityAlgorithmInfo zbuffer_info();
VisibilityAlgorithmInfo raycast_info();
VisibilityAlgorithmInfo raycast_kdtree_info();
VisibilityAlgorithmInfo scanline_zbuffer_info();
VisibilityAlgorithmInfo scanline_info();
VisibilityAlgorithmInfo painter_info();
VisibilityAlgorithmInfo warnock_info();

}  // namespace cgw
