#include "gui/pane.h"

namespace cgw::gui {

PaneRequest Pane::request(std::uint64_t scene_version, int repeat) const {
  const Choice* choice = stage_choice(recipe, stage);
  PaneRequest r;
  r.algorithm = choice != nullptr ? choice->name : recipe.get(stage);
  r.options = stage_options(recipe, stage);
  r.scene_version = scene_version;
  r.repeat = repeat;
  r.record_trace = true;
  r.recipe = recipe;
  r.stage = stage;
  return r;
}

}  // namespace cgw::gui
