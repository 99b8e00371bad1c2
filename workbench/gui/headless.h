// The window's frame without a window: the same WorkbenchApp::frame() drawn by ImGui's OpenGL2
// backend into an OSMesa buffer (ImGui's OpenGL3 backend cannot load its functions from OSMesa),
// then read back. `workbench screenshot` and the tests use it.
#pragma once

#include "gui/app.h"
#include "io/image.h"

namespace cgw::gui {

struct HeadlessFrame {
  Image8 image;
  double ms_per_frame = 0.0;  // ImGui frame + drawing + read-back, the runs excluded
  std::string scene_error;    // as the window shows it
};

// Runs the panes to completion, then draws `frames` frames (the first lays out what later ones
// show) and returns the last.
HeadlessFrame render_headless(const GuiOptions& options, int width, int height, int frames);

}  // namespace cgw::gui
