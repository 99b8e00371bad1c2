#include "common/vector_clones.h"

#include <atomic>

namespace cgw {

bool cpu_has_wide_lanes() {
#if CGW_HAS_WIDE_LANES
  static const bool has = (__builtin_cpu_init(), true) && __builtin_cpu_supports("avx512f") &&
                          __builtin_cpu_supports("avx512bw") &&
                          __builtin_cpu_supports("avx512dq") && __builtin_cpu_supports("avx512vl");
  return has;
#else
  return false;
#endif
}

namespace {
std::atomic<bool> g_wide_lanes_allowed{true};
}  // namespace

bool wide_lanes_enabled() {
  return g_wide_lanes_allowed.load(std::memory_order_relaxed) && cpu_has_wide_lanes();
}
int vector_lanes() { return wide_lanes_enabled() ? 8 : 4; }
bool allow_wide_lanes(bool allow) { return g_wide_lanes_allowed.exchange(allow); }

}  // namespace cgw
