#include "report/stats_json.h"

#include <cmath>

namespace cgw {
namespace {

nlohmann::ordered_json number(double v) {
  if (v == std::floor(v) && std::fabs(v) < 9e15) return static_cast<std::int64_t>(v);
  return v;
}

}  // namespace

nlohmann::ordered_json stats_json(const Scene& scene, const ScreenScene& screen,
                                  const VisibilityExperiment& experiment) {
  nlohmann::ordered_json doc;
  doc["format_version"] = kStatsFormatVersion;
  doc["scene"] = scene.source;
  doc["width"] = screen.width();
  doc["height"] = screen.height();
  doc["polygons"] = scene.polygons.size();
  doc["dropped_zero_area"] = scene.dropped_zero_area;
  doc["warnings"] = scene.warnings;
  doc["results"] = nlohmann::ordered_json::array();
  for (const VisibilityResult& r : experiment.results) {
    nlohmann::ordered_json item;
    item["family"] = "visibility";
    item["algorithm"] = r.run.algorithm;
    item["label"] = r.run.label;
    item["cull"] = r.run.cull;
    item["options"] = nlohmann::ordered_json::object();
    // The cull stage stays among the options too, where format 1 always had it.
    item["options"]["cull"] = r.run.cull;
    for (const auto& [k, v] : r.run.options) item["options"][k] = v;
    item["time_ms"] = {{"median", r.run.time.median_ms},
                       {"min", r.run.time.min_ms},
                       {"max", r.run.time.max_ms},
                       {"repeat", r.run.time.repeat}};
    item["counters"] = nlohmann::ordered_json::object();
    for (const Counter& c : r.run.frame.counters.all()) item["counters"][c.name] = number(c.value);
    item["error"] = {{"reference", experiment.reference_name},
                     {"pixels_differing", r.error.pixels_differing},
                     {"fraction", r.error.fraction}};
    doc["results"].push_back(std::move(item));
  }
  return doc;
}

nlohmann::ordered_json trace_json(const std::string& algorithm, const Trace& trace) {
  nlohmann::ordered_json doc;
  doc["algorithm"] = algorithm;
  doc["events_seen"] = trace.events_seen();
  doc["events_kept"] = trace.events().size();
  doc["truncated"] = trace.truncated();
  doc["events"] = trace.events();
  return doc;
}

}  // namespace cgw
