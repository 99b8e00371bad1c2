// A map's colour bar (measure/visualize.h's ColorBar) in the window: its title, the colours from
// low to high and the labelled values, drawn with ImGui's draw list under a pane's image.
#pragma once

#include "measure/visualize.h"

namespace cgw::gui {

// Takes the next `width` x (two lines and the strip) of the window's layout.
void color_bar_widget(const ColorBar& bar, float width);

}  // namespace cgw::gui
