// A visibility run as a pane shows it. Kept apart from the family so the trace drawing
// (visibility_trace.cpp) and the tests can read it.
#pragma once

#include <memory>
#include <optional>
#include <vector>

#include "gui/pane_family.h"
#include "accel/screen_ray_caster.h"
#include "pipeline/screen_scene.h"
#include "visibility/frame.h"
#include "visibility/trace.h"

namespace cgw::gui {

class VisibilityOutput final : public PaneOutput {
 public:
  VisibilityFrame frame;
  std::shared_ptr<const VisibilityFrame> reference_frame;
  std::shared_ptr<const ScreenScene> screen;  // for outlines of polygons in trace steps
  std::vector<Rgb8> polygon_colors;           // by id - 1, as shaded
  std::vector<std::string> polygon_names;     // by id - 1: the file's name, else its origin
  std::vector<std::size_t> row_steps;         // by image row: first scanline step there, or npos
  std::optional<Trace> trace;
  // Built on the first probe: what is under the hovered pixel in world terms, by the same
  // pick() as `workbench pick`.
  mutable std::shared_ptr<const ScreenRayCaster> picker;

  std::vector<std::string> probe(int x, int y) const override;
  std::size_t trace_steps() const override { return trace ? trace->events().size() : 0; }
  std::string trace_note() const override;
  std::string describe_step(std::size_t step) const override;
  void draw_trace(const ImageCanvas& canvas, std::size_t step, int hovered_row) const override;
  std::optional<std::size_t> step_for_row(int row) const override;
};

// Per-pixel counters recovered from a complete trace (depth writes of the z-buffer, the level
// of Warnock's window that decided each pixel); none when the trace is truncated.
std::vector<PixelLayer> layers_from_trace(const Trace& trace, int width, int height);
// By image row, the first step of a scanline or interval event on it (npos where none).
std::vector<std::size_t> scanline_steps_by_row(const Trace& trace, int height);

}  // namespace cgw::gui
