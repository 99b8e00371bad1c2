// A map's colour bar (measure/visualize.h's ColorBar) in the window: its title, the colours from
// low to high and the labelled values, drawn with ImGui's draw list under a pane's image.
#pragma once

#include "measure/visualize.h"

namespace cgw::gui {

// Takes the next `width` x color_bar_height() of the window's layout.
void color_bar_widget(const ColorBar& bar, float width);
// Its height at the current text size: the title, the strip, its ticks and their labels.
float color_bar_height();

}  // namespace cgw::gui
