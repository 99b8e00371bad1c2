// Cooperative cancellation of long runs (the window's Cancel button). A thread that may be
// asked to stop installs its flag with a CancelScope; long loops of the algorithms call
// throw_if_cancelled() once per row, scanline or window, which costs one thread-local read,
// and unwind with Cancelled when the flag is set. Without a scope it never throws, so the CLI
// and the tests run exactly as before. Threads an algorithm starts itself (bands) do not
// inherit the flag: they finish their share, which is bounded.
#pragma once

#include <atomic>
#include <stdexcept>

namespace cgw {

class Cancelled : public std::runtime_error {
 public:
  Cancelled() : std::runtime_error("cancelled") {}
};

class CancelScope {
 public:
  explicit CancelScope(const std::atomic<bool>& flag);
  ~CancelScope();
  CancelScope(const CancelScope&) = delete;
  CancelScope& operator=(const CancelScope&) = delete;

 private:
  const std::atomic<bool>* previous_;
};

void throw_if_cancelled();

}  // namespace cgw
