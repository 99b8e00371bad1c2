// The visibility family in a pane: the registry's algorithms, their frames shaded flat, depth
// complexity (and per-pixel counters read from the trace) as heat maps, the error against the
// reference (ray casting), and the replay of each algorithm's trace.
#pragma once

#include "gui/pane_family.h"

namespace cgw::gui {

const PaneFamily& visibility_family();

}  // namespace cgw::gui
