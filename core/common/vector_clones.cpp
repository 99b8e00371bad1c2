#include "common/vector_clones.h"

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

}  // namespace cgw
