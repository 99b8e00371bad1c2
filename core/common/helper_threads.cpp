#include "common/helper_threads.h"

#include <condition_variable>
#include <mutex>
#include <thread>
#include <vector>

namespace cgw {
namespace {

class HelperPool {
 public:
  ~HelperPool() {
    {
      const std::lock_guard lock(mutex_);
      stopping_ = true;
    }
    wake_.notify_all();
    threads_.clear();  // joins
  }

  void run(int helpers, const std::function<void()>& task) {
    const std::unique_lock caller(caller_mutex_, std::try_to_lock);
    if (!caller.owns_lock() || helpers <= 0) {
      task();
      return;
    }
    {
      const std::lock_guard lock(mutex_);
      while (static_cast<int>(threads_.size()) < helpers)
        threads_.emplace_back([this] { serve(); });
      task_ = &task;
      wanted_ = helpers;
    }
    wake_.notify_all();
    struct Retire {  // also if task() throws
      HelperPool& pool;
      ~Retire() {
        std::unique_lock lock(pool.mutex_);
        pool.task_ = nullptr;  // a helper waking from now on does nothing
        pool.wanted_ = 0;
        pool.idle_.wait(lock, [this] { return pool.active_ == 0; });
      }
    } retire{*this};
    task();
  }

 private:
  void serve() {
    std::unique_lock lock(mutex_);
    for (;;) {
      wake_.wait(lock, [this] { return stopping_ || (task_ != nullptr && wanted_ > 0); });
      if (stopping_) return;
      --wanted_;
      ++active_;
      const std::function<void()>* task = task_;
      lock.unlock();
      (*task)();
      lock.lock();
      if (--active_ == 0) idle_.notify_all();
    }
  }

  std::mutex caller_mutex_;  // one task at a time has the helpers
  std::mutex mutex_;
  std::condition_variable wake_, idle_;
  const std::function<void()>* task_ = nullptr;
  int wanted_ = 0;  // helpers the current task may still take
  int active_ = 0;  // helpers inside the current task
  bool stopping_ = false;
  std::vector<std::jthread> threads_;
};

}  // namespace

void run_with_helpers(int helpers, const std::function<void()>& task) {
  static HelperPool pool;
  pool.run(helpers, task);
}

}  // namespace cgw
