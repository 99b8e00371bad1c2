#include "common/progress.h"

#include <utility>

namespace cgw {
namespace {
thread_local ProgressScope* current_scope = nullptr;
}  // namespace

ProgressScope::ProgressScope(Sink sink, std::chrono::milliseconds first_after,
                             std::chrono::milliseconds every)
    : sink_(std::move(sink)),
      start_(std::chrono::steady_clock::now()),
      next_(start_ + first_after),
      every_(every),
      previous_(current_scope) {
  current_scope = this;
}

ProgressScope::~ProgressScope() { current_scope = previous_; }

bool ProgressScope::due() {
  const auto now = std::chrono::steady_clock::now();
  if (now < next_) return false;
  next_ = now + every_;
  return true;
}

double ProgressScope::seconds_elapsed() const {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - start_).count();
}

ProgressScope* current_progress_scope() { return current_scope; }

}  // namespace cgw
