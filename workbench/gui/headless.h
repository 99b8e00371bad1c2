// The window's frame without a window: the same WorkbenchApp::frame() drawn by ImGui's OpenGL2
// backend into an OSMesa buffer (ImGui's OpenGL3 backend cannot load its functions from OSMesa),
// then read back. `workbench screenshot` and the tests use it.
#pragma once

#include <functional>
#include <memory>

#include "gui/app.h"
#include "io/image.h"

namespace cgw::gui {

// An off-screen buffer with its own ImGui context and the OpenGL2 backend. One at a time per
// thread (ImGui's current context is global).
class HeadlessCanvas {
 public:
  HeadlessCanvas(int width, int height);
  ~HeadlessCanvas();
  HeadlessCanvas(const HeadlessCanvas&) = delete;
  HeadlessCanvas& operator=(const HeadlessCanvas&) = delete;

  const GlFunctions& gl() const;
  // Draws one frame of `app` (ImGui frame, OpenGL2 backend) and reads it back.
  Image8 draw(WorkbenchApp& app);
  // The same for any ImGui content (a widget alone, in the tests).
  Image8 draw(const std::function<void()>& content);

 private:
  struct Parts;
  std::unique_ptr<Parts> parts_;
  int width_, height_;
};

struct HeadlessFrame {
  Image8 image;
  double ms_per_frame = 0.0;  // ImGui frame + drawing + read-back, the runs excluded
  std::string scene_error;    // as the window shows it
};

// Runs the panes to completion, then draws `frames` frames (the first lays out what later ones
// show) and returns the last.
HeadlessFrame render_headless(const GuiOptions& options, int width, int height, int frames);

}  // namespace cgw::gui
