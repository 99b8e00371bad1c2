// One pane of the window: its recipe and the family it is measured in (frame/pane_model.h), how
// it shows the result, its own camera (used when cameras are unlinked), its result and the
// texture showing it.
#pragma once

#include <memory>
#include <string>
#include <vector>

#include "gui/gl_functions.h"
#include "gui/pane_output.h"
#include "gui/trace_player.h"
#include "gui/views.h"

namespace cgw::gui {

struct Pane {
  const PaneFamily* family = nullptr;
  Stage stage = Stage::visibility;  // the stage the pane is about: its first combo box
  Recipe recipe;                    // every stage's choice, options complete
  bool other_options = false;       // the other stages' options shown

  ViewMode view = ViewMode::image;
  std::string layer;   // heat view: the per-pixel counter
  int diff_with = -1;  // diff view: the other pane (-1: the next one)

  Camera camera;
  std::uint64_t camera_version = 0;  // of the own camera, when unlinked
  bool needs_run = true;
  std::uint64_t waiting_for = 0;  // ticket of the run whose result the pane waits for; 0: none
  std::uint64_t shown = 0;        // ticket of the run it shows
  std::shared_ptr<const PaneOutput> output;  // kept while a newer run is on its way

  bool show_trace = false;
  TracePlayer player;
  // For a replay that builds the image (Warnock's): by pixel, the step that decided it
  // (pixel_decision_steps()), for the output `decided_for`.
  std::vector<std::uint32_t> decided_steps;
  const PaneOutput* decided_for = nullptr;
  float controls_height = 0.0f;  // what its controls took last frame

  std::unique_ptr<GlTexture> texture;
  std::string texture_key;  // what the texture shows; re-uploaded when it changes
  std::string view_key;     // what view_shown was made for
  View view_shown;          // its caption and counts

  std::string label() const { return pane_label(recipe, stage); }
  // What the worker is asked to run.
  PaneRequest request(std::uint64_t scene_version, int repeat) const;
};

}  // namespace cgw::gui
