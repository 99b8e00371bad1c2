#include "gui/background_runner.h"

#include <exception>
#include <utility>

#include "common/cancel.h"

namespace cgw::gui {

std::shared_ptr<const PaneOutput> run_pane_job(const PaneJob& job,
                                               const std::atomic<bool>& cancel) {
  return run_pane(job.scene, job.family != nullptr ? *job.family : *pane_families().front(),
                  job.request, cancel);
}

BackgroundRunner::BackgroundRunner(PaneJobRunner run)
    : run_(std::move(run)), thread_([this] { work(); }) {}

BackgroundRunner::~BackgroundRunner() {
  {
    const std::lock_guard lock(mutex_);
    quit_ = true;
    cancel_ = true;
    stop_now_ = true;
  }
  wake_.notify_all();
  thread_.join();
}

void BackgroundRunner::start(std::vector<PaneJob> jobs) {
  {
    const std::lock_guard lock(mutex_);
    pending_ = std::move(jobs);
    has_pending_ = true;
    cancel_ = true;  // the running batch stops after its current job
    status_.busy = true;
    status_.done = 0;
    status_.total = pending_.size();
  }
  wake_.notify_all();
}

void BackgroundRunner::cancel() {
  const std::lock_guard lock(mutex_);
  pending_.clear();
  has_pending_ = false;
  cancel_ = true;
  stop_now_ = true;
  if (!running_batch_) {  // a batch queued but not picked up: nobody else would end it
    status_ = {};
    idle_.notify_all();
  }
}

RunnerStatus BackgroundRunner::status() const {
  const std::lock_guard lock(mutex_);
  return status_;
}

std::vector<PaneResult> BackgroundRunner::take_finished() {
  const std::lock_guard lock(mutex_);
  return std::exchange(finished_, {});
}

void BackgroundRunner::wait_idle() {
  std::unique_lock lock(mutex_);
  idle_.wait(lock, [this] { return !status_.busy; });
}

void BackgroundRunner::work() {
  std::unique_lock lock(mutex_);
  while (true) {
    wake_.wait(lock, [this] { return quit_ || has_pending_; });
    if (quit_) return;
    std::vector<PaneJob> jobs = std::move(pending_);
    pending_.clear();
    has_pending_ = false;
    cancel_ = false;
    stop_now_ = false;
    status_ = {true, 0, jobs.size(), ""};
    running_batch_ = true;
    for (PaneJob& job : jobs) {
      if (cancel_) break;
      status_.running = job.label;
      lock.unlock();
      std::shared_ptr<const PaneOutput> output;
      try {
        const CancelScope stoppable(stop_now_);
        output = run_(job, cancel_);
      } catch (const Cancelled&) {
        output = nullptr;  // stopped midway: nothing to show
      } catch (const std::exception& e) {
        output = failed_output(job.label, e.what());
      }
      lock.lock();
      if (output) finished_.push_back({job.pane, job.ticket, std::move(output)});
      ++status_.done;
      if (cancel_) break;
    }
    status_.running.clear();
    running_batch_ = false;
    if (!has_pending_) {
      status_.busy = false;
      idle_.notify_all();
    }
  }
}

}  // namespace cgw::gui
