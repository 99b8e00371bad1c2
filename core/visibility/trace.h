// A bounded record of an algorithm's steps, for teaching: the GUI replays it and
// `workbench render --trace` writes it. Algorithms receive a Trace* that is null when nobody
// asked and test it with tracing(), so recording off costs one predictable branch per step.
// That it costs nothing measurable is measured, not assumed: a build with
// -DCGW_COMPILE_OUT_TRACES=ON turns tracing() into a constant false, the compiler removes every
// trace site, and scripts/measure_trace_cost.sh times the same benchmarks in both builds
// (docs/visibility.md has the table). The z-buffer's per-fragment loop has no test at all: its
// untraced loop is a separate instantiation.
#pragma once

#include <cstddef>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

namespace cgw {

#ifdef CGW_NO_TRACES
inline constexpr bool kTracesCompiledIn = false;
#else
inline constexpr bool kTracesCompiledIn = true;
#endif

class Trace;
// Whether this run records its steps: every trace site asks this, nothing else.
inline bool tracing(const Trace* trace) { return kTracesCompiledIn && trace != nullptr; }

class Trace {
 public:
  static constexpr std::size_t kDefaultMaxEvents = 100'000;
  explicit Trace(std::size_t max_events = kDefaultMaxEvents) : max_events_(max_events) {}

  // Appends one step, e.g. {"step": "swap", "p": 3, "q": 5}. Past the limit, steps are counted
  // but not kept.
  void record(nlohmann::ordered_json event) {
    ++seen_;
    if (events_.size() < max_events_) events_.push_back(std::move(event));
  }
  bool full() const { return events_.size() >= max_events_; }
  const std::vector<nlohmann::ordered_json>& events() const { return events_; }
  std::size_t events_seen() const { return seen_; }
  bool truncated() const { return seen_ > events_.size(); }
  std::size_t max_events() const { return max_events_; }

 private:
  std::size_t max_events_;
  std::size_t seen_ = 0;
  std::vector<nlohmann::ordered_json> events_;
};

}  // namespace cgw
