// Threads started once and kept for the whole process, lent to a task that hands out its own
// work (the z-buffer's bands and bins): run_with_helpers(n, task) calls task() on the calling
// thread and on up to n helper threads that wake in time, and returns when the calling
// thread's call has returned and every helper that joined in has returned.
//
// Why not a thread per call (bands.h): a new thread must first be scheduled, and on a busy
// 2-core machine that waits for a time slice (milliseconds), while the caller waits to join
// it even when it had nothing left to do. Here a helper that wakes late finds the task
// retired and does nothing, so the caller never waits for a thread that did no work.
//
// The task must hand out its work itself (a counter, a queue) so that whoever runs it finishes
// it: one caller alone must complete it. It must not throw (catch inside, rethrow after).
// A second caller while the helpers are lent runs its task alone.
#pragma once

#include <functional>

namespace cgw {

void run_with_helpers(int helpers, const std::function<void()>& task);

}  // namespace cgw
