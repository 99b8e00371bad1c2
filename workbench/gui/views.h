// What a pane's image area shows: the algorithm's image, a per-pixel counter as a heat map, the
// error against the family's reference as a heat map, where it differs from another pane, or
// one channel of the image in a colour model (color/channel_image.h); with the colour bar of the
// maps (measure/visualize.h). Texture panes show their error and their difference from another
// pane signed, on a diverging map (luma: red brighter, blue darker), leaving out what is within
// a threshold: a filter's image differs from another's by a step or two on nearly every edge.
#pragma once

#include <cstdint>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "gui/pane_output.h"
#include "io/image.h"
#include "measure/visualize.h"

namespace cgw::gui {

enum class ViewMode { image, heat, error, diff, channels };
inline constexpr ViewMode kViewModes[] = {ViewMode::image, ViewMode::heat, ViewMode::error,
                                          ViewMode::diff, ViewMode::channels};

std::string_view to_string(ViewMode mode);
std::optional<ViewMode> view_mode_from_string(std::string_view name);

struct ViewRequest {
  ViewMode mode = ViewMode::image;
  std::string layer;           // heat: the per-pixel counter by name (empty: the first);
                               // channels: the colour model's channel, "hsv/S" (empty: "hsv/H")
  std::uint32_t heat_max = 0;  // one scale for every pane showing this layer; 0: own max
  float error_max = 0.0f;      // one scale for every pane's error; 0: own max
  const PaneOutput* other = nullptr;  // diff: the pane compared with
  int threshold_steps = 1;  // texture panes' signed views: |error| within this many 8-bit steps
                            // is left unmarked
};

struct View {
  Image8 image;
  std::string caption;              // what the colours mean
  std::uint64_t pixels_marked = 0;  // error/diff: pixels that differ
  std::optional<ColorBar> bar;      // the map's scale and unit (heat, error, texture diff)
};

View make_view(const PaneOutput& out, const ViewRequest& request);

// Largest value of a layer over several panes (for a shared heat scale).
std::uint32_t layer_max(const PaneOutput& out, const std::string& layer);
float error_max(const PaneOutput& out);
const PixelLayer* find_layer(const PaneOutput& out, const std::string& layer);

}  // namespace cgw::gui
