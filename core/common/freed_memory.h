// Process set-up shared by the workbench and the benchmarks, so that both time the algorithms
// the same way.
#pragma once

namespace cgw {

// Each run allocates its frame (ids, depth, counters per pixel). By default glibc hands large
// blocks back to the kernel when they are freed, so the next run page-faults them in again; on
// the virtual machines this runs on a fault costs microseconds, which made a 1 ms z-buffer frame
// take 7 ms. Keeping freed memory for reuse times the algorithms, not the kernel.
void keep_freed_memory_for_reuse();

}  // namespace cgw
