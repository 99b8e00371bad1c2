// Progress lines for long runs, for a person waiting on a command. An algorithm that may run for
// minutes on a hard input (the painter on interpenetrating soups, brute-force ray casting on a
// heavy mesh) says what it has done so far; a ProgressScope, installed by the command line,
// prints that to stderr once the run has taken longer than `first_after`, then at most every
// `every`. Without a scope report_progress() is one thread-local read and never calls `describe`,
// so tests, benches and the window run exactly as before.
#pragma once

#include <chrono>
#include <functional>
#include <string>

namespace cgw {

class ProgressScope {
 public:
  using Sink = std::function<void(const std::string& line)>;
  ProgressScope(Sink sink, std::chrono::milliseconds first_after, std::chrono::milliseconds every);
  ~ProgressScope();
  ProgressScope(const ProgressScope&) = delete;
  ProgressScope& operator=(const ProgressScope&) = delete;

  // Internal to report_progress: whether a line is due now (and if so, the next one is scheduled).
  bool due();
  double seconds_elapsed() const;
  void emit(const std::string& line) const { sink_(line); }

 private:
  Sink sink_;
  std::chrono::steady_clock::time_point start_, next_;
  std::chrono::milliseconds every_;
  ProgressScope* previous_;
};

ProgressScope* current_progress_scope();

// `describe(seconds_elapsed)` returns the line; it is called only when a line is due.
template <typename Describe>
void report_progress(Describe&& describe) {
  ProgressScope* scope = current_progress_scope();
  if (scope == nullptr || !scope->due()) [[likely]]
    return;
  scope->emit(describe(scope->seconds_elapsed()));
}

}  // namespace cgw
