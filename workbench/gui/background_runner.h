// Runs the panes' algorithms off the UI thread, one pane after another, so the window keeps
// drawing. A new batch replaces the one running: that one stops after its current job and the
// rest of it is skipped; the current job's result is still delivered (it is newer than what its
// pane shows, so a pane follows a camera drag). cancel() stops the running job itself, within a
// row or scanline of its algorithm (common/cancel.h), and delivers nothing for it.
#pragma once

#include <atomic>
#include <condition_variable>
#include <functional>
#include <memory>
#include <mutex>
#include <string>
#include <thread>
#include <vector>

#include "gui/pane_output.h"

namespace cgw::gui {

struct PaneJob {
  int pane = 0;
  std::uint64_t ticket = 0;  // handed back with the result
  const PaneFamily* family = nullptr;
  Scene scene;
  PaneRequest request;
  std::string label;  // for the progress line
};

// What a job runs: run_pane() of the pane model, unless a test asks for something else.
using PaneJobRunner = std::function<std::shared_ptr<const PaneOutput>(
    const PaneJob&, const std::atomic<bool>& cancel)>;
std::shared_ptr<const PaneOutput> run_pane_job(const PaneJob& job, const std::atomic<bool>& cancel);

struct PaneResult {
  int pane = 0;
  std::uint64_t ticket = 0;
  std::shared_ptr<const PaneOutput> output;
};

struct RunnerStatus {
  bool busy = false;
  std::size_t done = 0, total = 0;
  std::string running;  // label of the job being run
};

class BackgroundRunner {
 public:
  explicit BackgroundRunner(PaneJobRunner run = run_pane_job);
  ~BackgroundRunner();
  BackgroundRunner(const BackgroundRunner&) = delete;
  BackgroundRunner& operator=(const BackgroundRunner&) = delete;

  void start(std::vector<PaneJob> jobs);
  void cancel();
  RunnerStatus status() const;
  // Results finished since the last call, in the order they finished.
  std::vector<PaneResult> take_finished();
  // Blocks until no batch is queued or running.
  void wait_idle();

 private:
  void work();

  const PaneJobRunner run_;
  mutable std::mutex mutex_;
  std::condition_variable wake_;
  std::condition_variable idle_;
  std::vector<PaneJob> pending_;
  bool has_pending_ = false;
  bool quit_ = false;
  bool running_batch_ = false;         // the worker is inside a batch (it resets busy when done)
  std::atomic<bool> cancel_{false};    // the batch: no further jobs
  std::atomic<bool> stop_now_{false};  // the running job too, through its cancellation points
  RunnerStatus status_;
  std::vector<PaneResult> finished_;
  std::thread thread_;
};

}  // namespace cgw::gui
