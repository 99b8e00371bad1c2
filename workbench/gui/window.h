// The workbench window: GLFW, ImGui's GLFW and OpenGL3 backends (the OpenGL3 backend loads its
// functions itself, so it reaches the window's GL, not OSMesa's), and WorkbenchApp::frame().
#pragma once

#include <filesystem>

#include "gui/app.h"

namespace cgw::gui {

struct WindowOptions {
  int width = 1400;
  int height = 900;
  // When > 0: quit after this many frames drawn with every pane's result in (for tests and
  // scripted captures), writing the last frame to `capture` if given.
  int frames = 0;
  std::filesystem::path capture;
  double max_wait_seconds = 120.0;  // with `frames`: give up waiting for results after this
};

// Returns the exit code: 0, or 1 when results did not arrive in time.
// Throws std::runtime_error when no window can be opened (no display).
int run_window(const GuiOptions& options, const WindowOptions& window);

}  // namespace cgw::gui
