// One pane of the window: which family, algorithm and options it runs, how it shows the result,
// its own camera (used when cameras are unlinked), its result and the texture showing it.
#pragma once

#include <memory>
#include <string>

#include "gui/gl_functions.h"
#include "gui/pane_family.h"
#include "gui/trace_player.h"
#include "gui/views.h"

namespace cgw::gui {

struct Pane {
  const PaneFamily* family = nullptr;
  std::string algorithm;
  OptionValues options;  // complete, defaults included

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

  std::unique_ptr<GlTexture> texture;
  std::string texture_key;  // what the texture shows; re-uploaded when it changes
  View view_shown;          // its caption and counts

  const AlgorithmEntry* entry(const std::vector<AlgorithmEntry>& algorithms) const;
  std::string label() const;
};

}  // namespace cgw::gui
