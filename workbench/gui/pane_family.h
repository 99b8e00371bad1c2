// What a pane needs from an algorithm family, so that the window does not know which family it
// shows. A family is one adapter file (visibility_family.cpp) plus one line in pane_families():
// it lists its algorithms from its registry, runs one on a scene, and returns a PaneOutput that
// carries the image, the per-pixel counters, the error against the family's reference, and knows
// how to describe a pixel and draw a step of its trace.
#pragma once

#include <atomic>
#include <cstdint>
#include <memory>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include <imgui.h>

#include "common/options.h"
#include "io/image.h"
#include "measure/counters.h"
#include "measure/timing.h"
#include "scene/scene.h"

namespace cgw::gui {

struct AlgorithmEntry {
  std::string name;
  std::string summary;
  std::vector<OptionSpec> options;
  bool is_reference = false;
};

// One pane's job. `scene_version` changes whenever the scene, its camera or its size changes,
// so a family may cache what depends only on the scene (its reference) under it.
// A scene version never handed out before in this process (families are shared by all apps).
std::uint64_t new_scene_version();

struct PaneRequest {
  std::string algorithm;
  OptionValues options;
  std::uint64_t scene_version = 0;
  int repeat = 1;             // timed runs; the time shown is their median
  bool record_trace = true;   // one more, untimed run records the steps
  // Steps kept. A step is a small JSON object (some 300 bytes), so this bounds a pane's trace to
  // a few tens of MB; it is `workbench render --trace`'s default too.
  std::size_t trace_limit = 100'000;
};

// A per-pixel counter as an image of counts (shown as a heat map).
struct PixelLayer {
  std::string name;
  std::vector<std::uint32_t> values;
};

// Where a pane's image lies on screen: maps image pixel coordinates to screen coordinates.
struct ImageCanvas {
  ImDrawList* draw = nullptr;
  ImVec2 origin;      // screen position of the image's top-left corner
  float scale = 1.0f; // screen pixels per image pixel
  ImVec2 at(double x, double y) const {
    return {origin.x + static_cast<float>(x) * scale, origin.y + static_cast<float>(y) * scale};
  }
};

class PaneOutput {
 public:
  virtual ~PaneOutput() = default;

  std::string label;  // "zbuffer:depth-format=fixed16"
  std::string failure;  // non-empty: the run failed with this message; nothing below is valid
  int width = 0, height = 0;
  Image8 image;
  std::vector<PixelLayer> layers;  // per-pixel counters; [0] is the default heat map
  std::string reference;           // the family's reference the error is measured against
  std::vector<float> error;        // per pixel, 0 where the pixel agrees with the reference
  std::string error_meaning;       // what the error values are, for the legend
  std::uint64_t pixels_differing = 0;
  double fraction_differing = 0.0;
  // What "the same pixel" means between two panes of this family (visibility: the polygon id).
  std::vector<std::uint32_t> identity;
  CounterSet counters;
  TimingStats time;

  // Lines that describe pixel (x, y), e.g. "id 3", "depth 0.5123".
  virtual std::vector<std::string> probe(int x, int y) const;
  virtual std::size_t trace_steps() const { return 0; }
  virtual std::string trace_note() const { return {}; }  // e.g. "first 200000 of 512000 steps"
  virtual std::string describe_step(std::size_t /*step*/) const { return {}; }
  // Draws the state after `step` over the image; `hovered_row` is -1 when the mouse is elsewhere.
  virtual void draw_trace(const ImageCanvas& /*canvas*/, std::size_t /*step*/, int /*hovered_row*/) const {}
  // The step that shows image row `row` (a scanline's), when the trace has one.
  virtual std::optional<std::size_t> step_for_row(int /*row*/) const { return std::nullopt; }
};

// A run that failed: only its label and message.
std::shared_ptr<const PaneOutput> failed_output(const std::string& label, const std::string& message);

class PaneFamily {
 public:
  virtual ~PaneFamily() = default;
  virtual std::string name() const = 0;
  virtual std::vector<AlgorithmEntry> algorithms() const = 0;
  // Called on the worker thread; `cancel` is checked between runs. Throws UsageError for bad
  // options and AlgorithmError when the algorithm refuses.
  virtual std::shared_ptr<const PaneOutput> run(const Scene& scene, const PaneRequest& request,
                                                const std::atomic<bool>& cancel) const = 0;
};

// Every family a pane can show, in combo-box order.
const std::vector<const PaneFamily*>& pane_families();
const PaneFamily* find_pane_family(std::string_view name);  // null when unknown

// "[FAMILY/]ALGORITHM[:OPTION=VALUE...]", e.g. "zbuffer:depth-format=fixed16" or
// "visibility/painter". The family defaults to the first. Throws UsageError naming what is valid.
struct PaneSpec {
  const PaneFamily* family = nullptr;
  std::string algorithm;
  OptionValues options;
};
PaneSpec parse_pane_spec(const std::string& text);
std::string pane_label(const std::string& algorithm, const OptionValues& options,
                       const std::vector<OptionSpec>& specs);
// For narrow places (table headers, plot points): "zbuffer:depth-format=fixed16" -> "zbuffer fixed16".
std::string short_label(const std::string& label);

}  // namespace cgw::gui
