// Frames by recipe in the stats JSON (docs/stats-format.md, "frames"): each frame's recipe, its
// counters of every stage, its times, and its error against the shading reference.
#pragma once

#include <nlohmann/json.hpp>

#include "frame/render_frame.h"

namespace cgw {

nlohmann::ordered_json recipe_json(const Recipe& recipe);
nlohmann::ordered_json frame_json(const Frame& frame, const FrameComparison* against,
                                  const std::string& reference_label);
nlohmann::ordered_json frame_experiment_json(const Scene& scene, const FrameExperiment& experiment);

}  // namespace cgw
