// N samples' set-up at once, in GCC vector types, for the loops compiled per instruction set
// (common/vector_clones.h): the levels of detail of N footprints, and the texel offsets and
// weights of N nearest or bilinear lookups into levels that repeat with power-of-two sides.
// Every number is the one the scalar code computes (unclamped_lod and clamp_lod in footprint.h,
// sample_{nearest,bilinear}_repeat_pow2 in texel_sampling.h), lane by lane, to the bit: the
// same operations in the same order, no fused multiply-add. The texel reads and sums stay per
// sample, one texel's four channels at a time.
//
// The operations (texel_lanes_ops.inc) are compiled twice: in cgw::texel_lanes for the baseline
// and AVX2 clones (four lanes), and in cgw::texel_lanes_wide for AVX-512 (eight lanes). Why
// twice: GCC lowers a function's vector operations for the function's own target before it
// inlines the function anywhere, so eight-lane helpers compiled for the baseline came into the
// AVX-512 loop already taken apart (comparisons ANDed together became one scalar comparison per
// lane) and that loop ran 30 % slower than four lanes. Compiled for AVX-512 they stay vectors.
//
// Everything is always inlined and passes vectors by reference (32-byte vectors by value have no
// fixed ABI without AVX).
#pragma once

#include <cmath>
#include <cstdint>
#include <cstring>
#include <glm/glm.hpp>
#include <limits>
#include <type_traits>

#include "common/vector_clones.h"
#include "texture/footprint.h"
#include "texture/lod_log2.h"

#if CGW_HAS_WIDE_LANES
#include <immintrin.h>  // all_lanes under AVX-512: a mask register
#endif

namespace cgw::texel_lanes {

// N lanes of each kind (4: 32-byte double vectors for AVX2; 8: 64-byte ones for AVX-512). A
// typedef, not `using`: GCC keeps a dependent vector_size only on a typedef.
template <int N>
struct Lanes {
  typedef double F64 __attribute__((vector_size(8 * N)));
  typedef std::int64_t I64 __attribute__((vector_size(8 * N)));
  typedef std::int32_t I32 __attribute__((vector_size(4 * N)));
  typedef float F32 __attribute__((vector_size(4 * N)));
};
// A texel's four channels.
using Channels = Lanes<4>::F32;

// N lookups' texels as offsets into their levels' texel arrays, and their bilinear weights
// (a nearest lookup uses o00 alone).
template <int N>
struct TapsOf {
  typename Lanes<N>::I32 o00, o10, o01, o11;
  typename Lanes<N>::F32 w00, w10, w01, w11;
};
using Taps = TapsOf<4>;

// A texel as four float lanes and back (glm::vec4 is four packed floats).
[[gnu::always_inline]] inline Channels lanes_of(const glm::vec4& texel) {
  Channels t;
  std::memcpy(&t, &texel, sizeof t);
  return t;
}
[[gnu::always_inline]] inline glm::vec4 vec4_of(const Channels& t) {
  glm::vec4 v;
  std::memcpy(&v, &t, sizeof v);
  return v;
}

}  // namespace cgw::texel_lanes

#define CGW_LANES_NAMESPACE texel_lanes
#include "texture/texel_lanes_ops.inc"
#undef CGW_LANES_NAMESPACE

#if CGW_HAS_WIDE_LANES
CGW_BEGIN_WIDE_LANES
#define CGW_LANES_NAMESPACE texel_lanes_wide
#define CGW_LANES_AVX512 1
#include "texture/texel_lanes_ops.inc"
#undef CGW_LANES_AVX512
#undef CGW_LANES_NAMESPACE
CGW_END_WIDE_LANES
#endif
