// A pane's output as the window draws it. All of the pane but the drawing is core's pane model
// (frame/pane_model.h: families, requests, running the recipe, what the views read, the probe);
// the window adds where an image lies on screen and how a step of a trace is drawn over it.
#pragma once

#include <imgui.h>

#include <cstddef>

#include "frame/pane_model.h"

namespace cgw::gui {

// The pane model under the window's names.
using cgw::find_pane_family;
using cgw::pane_families;
using cgw::PaneFamily;
using cgw::PaneOutput;
using cgw::PaneRequest;
using cgw::PixelLayer;

// Where a pane's image lies on screen: maps image pixel coordinates to screen coordinates.
struct ImageCanvas {
  ImDrawList* draw = nullptr;
  ImVec2 origin;       // screen position of the image's top-left corner
  float scale = 1.0f;  // screen pixels per image pixel
  ImVec2 at(double x, double y) const {
    return {origin.x + static_cast<float>(x) * scale, origin.y + static_cast<float>(y) * scale};
  }
};

// Draws the state after `step` of the pane's visibility trace over its image, the way the course
// draws each algorithm's steps (trace_drawing.cpp).
void draw_trace(const PaneOutput& out, const ImageCanvas& canvas, std::size_t step);

}  // namespace cgw::gui
