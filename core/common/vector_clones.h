// CGW_VECTOR_CLONES before a function with a loop the compiler vectorises: it is compiled twice,
// for AVX2 and for the x86-64 baseline (SSE2), and the loader picks the one the CPU runs
// (GCC/Clang function multi-versioning through an ifunc). "avx2" does not enable FMA, and
// -ffp-contract=off (CMakeLists.txt) forbids it anyway, so a * b + c is rounded twice and both
// clones give the same bits. Elsewhere it is empty.
//
// A cloned function must not throw: GCC 12 treats a call through the clone dispatcher as
// nothrow, so an exception thrown inside (or through) a clone calls std::terminate (checked with
// a two-file program). Mark clones noexcept and keep cancellation checks, allocation and
// tracing outside them.
//
// A lambda inside a cloned function is a function of its own and gets the baseline target: one
// the compiler keeps out of line runs as SSE2 code in the AVX2 clone, its 32-byte vectors
// through memory (a two-sample bilinear pass ran 1.6-1.7 times slower so, docs/measurements/
// texture-history.md, step 9). Mark a lambda that handles vectors __attribute__((always_inline)).
#pragma once

#if defined(__x86_64__) && defined(__GNUC__) && !defined(CGW_NO_VECTOR_CLONES)
#define CGW_VECTOR_CLONES __attribute__((target_clones("avx2", "default")))
#else
#define CGW_VECTOR_CLONES
#endif

// CGW_BEGIN_WIDE_LANES ... CGW_END_WIDE_LANES around code written for eight double lanes: every
// function defined between them is compiled for AVX-512 (x86-64-v4), to be called only where
// cpu_has_wide_lanes(). The same rules as for the clones (noexcept, no FMA).
#if defined(__x86_64__) && defined(__GNUC__) && !defined(CGW_NO_VECTOR_CLONES)
#define CGW_HAS_WIDE_LANES 1
#define CGW_BEGIN_WIDE_LANES _Pragma("GCC push_options") _Pragma("GCC target(\"arch=x86-64-v4\")")
#define CGW_END_WIDE_LANES _Pragma("GCC pop_options")
#else
#define CGW_HAS_WIDE_LANES 0
#endif

namespace cgw {
// Whether this CPU runs the code between CGW_BEGIN_WIDE_LANES and CGW_END_WIDE_LANES (AVX-512
// F, BW, DQ and VL).
bool cpu_has_wide_lanes();
// Whether the eight-lane paths run: where the CPU has them, unless allow_wide_lanes(false) asked
// for the four-lane ones (the tests check both paths on such a CPU, the benchmarks time both).
bool wide_lanes_enabled();
// The lanes those paths take now: 8 where wide_lanes_enabled(), else 4.
int vector_lanes();
// Returns the setting it replaces.
bool allow_wide_lanes(bool allow);

// allow_wide_lanes(allow) for a scope, the setting before it put back however the scope ends.
class WideLanesAllowed {
 public:
  explicit WideLanesAllowed(bool allow) : before_(allow_wide_lanes(allow)) {}
  ~WideLanesAllowed() { allow_wide_lanes(before_); }
  WideLanesAllowed(const WideLanesAllowed&) = delete;
  WideLanesAllowed& operator=(const WideLanesAllowed&) = delete;

 private:
  bool before_;
};
}  // namespace cgw
