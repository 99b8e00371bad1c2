// A pane's output as the window draws it. All of the pane but the drawing is core's pane model
// (frame/pane_model.h: families, requests, running the recipe, what the views read, the probe);
// the window adds where an image lies on screen and how a step of a trace is drawn over it.
#pragma once

#include <imgui.h>

#include <cstddef>
#include <cstdint>
#include <glm/glm.hpp>
#include <string>
#include <string_view>
#include <vector>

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

// What step k of a trace looks like over the image: shapes in image pixel coordinates, in
// drawing order (trace_drawing.cpp draws each algorithm's steps the way the course does).
struct TraceShape {
  enum class Kind {
    outline,      // a closed polygon through `points`
    line,         // from points[0] to points[1]
    rect,         // corners points[0] and points[1]
    filled_rect,  // the same, filled
    label,        // `text` at points[0]
  };
  Kind kind = Kind::outline;
  std::vector<glm::dvec2> points;
  ImU32 color = 0;
  float thickness = 1.0f;
  std::string text;
  bool current = false;  // drawn for the current step itself (not for the steps before it)
};

struct TraceDrawing {
  std::vector<TraceShape> shapes;
  // Non-empty where the algorithm's table has no drawing for the step: said on the image.
  std::string note;
};

// The drawing of the state after `step` of the pane's visibility trace. Each algorithm has a
// table, step name -> drawer, under the names of visibility/trace_steps.h; a step missing from
// it is drawn as a note saying so.
TraceDrawing trace_drawing(const PaneOutput& out, std::size_t step);
// Whether `algorithm`'s table draws `step` (the tests hold it to every step recorded).
bool has_step_drawer(std::string_view algorithm, std::string_view step);
// Draws trace_drawing(out, step) over the pane's image.
void draw_trace(const PaneOutput& out, const ImageCanvas& canvas, std::size_t step);
// A pixel's ray tree over the image (ray_tree_drawing.cpp); `scene` sizes the rays that miss.
void draw_ray_tree(const RayTree& tree, const ScreenScene& screen, const ImageCanvas& canvas,
                   const Scene* scene);

// Traces that build the image region by region (Warnock's windows): by pixel, the step that
// decided it (kNotDecided where no kept step did). Empty for the other algorithms.
inline constexpr std::uint32_t kNotDecided = 0xFFFFFFFFu;
std::vector<std::uint32_t> pixel_decision_steps(const PaneOutput& out);
// `view` as it stands after `step`: the pixels decided so far, the others hatched grey.
Image8 image_at_step(const Image8& view, const std::vector<std::uint32_t>& decided,
                     std::size_t step);

}  // namespace cgw::gui
