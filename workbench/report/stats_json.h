// The stats JSON: a contract scripts rely on (docs/stats-format.md).
#pragma once

#include <nlohmann/json.hpp>

#include "measure/visibility_experiment.h"
#include "scene/scene.h"

namespace cgw {

inline constexpr int kStatsFormatVersion = 1;

nlohmann::ordered_json stats_json(const Scene& scene, const ScreenScene& screen,
                                  const VisibilityExperiment& experiment);

// {"algorithm": ..., "events_seen": N, "events_kept": M, "truncated": bool, "events": [...]}
nlohmann::ordered_json trace_json(const std::string& algorithm, const Trace& trace);

}  // namespace cgw
