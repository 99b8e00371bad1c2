// Each visibility algorithm's trace steps in words, one table per algorithm: step name ->
// describer. A step reads as the course says it ("painter: swap P=3 Q=5 (test (d) failed ...)"),
// not as the JSON the algorithm recorded. The window's step-through prints these and draws each
// step with a table of its own under the same step names (workbench/gui/trace_drawing.cpp); a
// test holds both tables to every step the algorithms record on the shipped scenes.
#pragma once

#include <nlohmann/json.hpp>
#include <string>
#include <string_view>
#include <vector>

namespace cgw {

using TraceEvent = nlohmann::ordered_json;

struct TraceStepDescriber {
  std::string_view step;                             // the event's "step"
  std::string (*describe)(const TraceEvent& event);  // the step in words
};

// The steps `algorithm` (a visibility registry name) records, or null for one that records
// none (the GL peer: its steps happen inside the driver).
const std::vector<TraceStepDescriber>* trace_step_describers(std::string_view algorithm);

// `event` of `algorithm`'s trace in words. A step the algorithm's table does not name is not
// passed over: it reads "painter: step 'xyz' (no description): {...}" with its record.
std::string describe_trace_step(std::string_view algorithm, const TraceEvent& event);

}  // namespace cgw
