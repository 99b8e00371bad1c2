// The texture-filtering family in a pane: the texture registry's filters run through the same
// experiment as `workbench texture` (z-buffer visibility, the scene's textures, the supersampled
// truth as the reference), per-pixel texel fetches and level of detail as heat maps, and the
// error against the truth (largest sRGB channel difference) as the error view.
#pragma once

#include <memory>

#include "gui/pane_family.h"
#include "texture/texture_experiment.h"

namespace cgw::gui {

const PaneFamily& texture_family();

// The message a pane shows for a scene without textured polygons.
inline constexpr const char* kNoTexturesMessage =
    "this scene has no textured polygons: open a textured scene (scenes/texture_*.json)";

// A texture run as a pane shows it; kept visible for the tests.
class TextureOutput final : public PaneOutput {
 public:
  std::shared_ptr<const TextureExperiment> prepared;  // screen, visibility, textures, truth
  TextureResult result;

  std::vector<std::string> probe(int x, int y) const override;
  std::string trace_note() const override { return "texture filters record no steps"; }
};

}  // namespace cgw::gui
