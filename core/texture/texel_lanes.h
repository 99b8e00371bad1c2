// Four samples' set-up at once, in GCC vector types, for the loops compiled per instruction set
// (common/vector_clones.h): the levels of detail of four footprints, and the texel offsets and
// weights of four nearest or bilinear lookups into levels that repeat with power-of-two sides.
// Every number is the one the scalar code computes (unclamped_lod and clamp_lod in footprint.h,
// sample_{nearest,bilinear}_repeat_pow2 in texel_sampling.h), lane by lane, to the bit: the
// same operations in the same order, no fused multiply-add. The texel reads and sums stay per
// sample, one texel's four channels at a time.
//
// Everything is always inlined and passes vectors by reference (32-byte vectors by value have no
// fixed ABI without AVX).
#pragma once

#include <cmath>
#include <cstdint>
#include <cstring>
#include <limits>

#include <glm/glm.hpp>

#include "texture/footprint.h"
#include "texture/lod_log2.h"

namespace cgw::texel_lanes {

using F64 = double __attribute__((vector_size(32)));
using I64 = std::int64_t __attribute__((vector_size(32)));
using I32 = std::int32_t __attribute__((vector_size(16)));
using F32 = float __attribute__((vector_size(16)));

// Four ints as four doubles, lane by lane: one vcvtdq2pd under AVX (GCC 12 splits
// __builtin_convertvector from four ints to four doubles into halves).
[[gnu::always_inline]] inline void to_doubles(const I32& i, F64& d) {
  for (int k = 0; k < 4; ++k) d[k] = static_cast<double>(i[k]);
}

// lod_log2_detail::log2_normal for four positive, normal, finite lanes (garbage in any other).
[[gnu::always_inline]] inline void log2_normal(const F64& x, F64& log2_x) {
  using namespace lod_log2_detail;
  const I64 bits = __builtin_bit_cast(I64, x);
  const F64 mantissa = __builtin_bit_cast(F64, (bits & std::int64_t(kMantissaBits)) | std::int64_t(kExponentOfOne));
  const I64 big = mantissa > kSqrt2;  // -1 where m is halved and e raised by one, else 0
  const F64 m = big ? mantissa * 0.5 : mantissa;
  const I32 e = __builtin_convertvector((bits >> 52) - 1023 - big, I32);
  F64 log2_m;
  log2_of_reduced(m, log2_m);
  F64 e_double;
  to_doubles(e, e_double);
  log2_x = e_double + log2_m;
}

// Four doubles from `from`, as lanes.
[[gnu::always_inline]] inline void load(const double* from, F64& lanes) { std::memcpy(&lanes, from, sizeof lanes); }

// The texture coordinates of footprints k..k+3 of the run, as lanes.
[[gnu::always_inline]] inline void uv_lanes(const FootprintRun& f, std::size_t k, F64& u, F64& v) {
  load(f.u + k, u), load(f.v + k, v);
}

// clamp_lod(unclamped_lod(f[k + m], width, height), lod) for m < 4 into lambda[m].
[[gnu::always_inline]] inline void clamped_lods(const FootprintRun& f, std::size_t k, int width, int height,
                                                const LodOptions& lod, double* lambda) {
  const double w = width, h = height;  // texel_axes: duv * (width, height)
  F64 xu, xv, yu, yv;
  load(f.du_dx + k, xu), load(f.dv_dx + k, xv), load(f.du_dy + k, yu), load(f.dv_dy + k, yv);
  xu *= w, xv *= h, yu *= w, yv *= h;
  const F64 dx = xu * xu + xv * xv, dy = yu * yu + yv * yv;  // glm::dot's order
  const F64 rho2 = dx < dy ? dy : dx;                        // std::max
  F64 log2_rho2;
  log2_normal(rho2, log2_rho2);
  F64 l = 0.5 * log2_rho2 + lod.bias;
  l = l < lod.min_lod ? lod.min_lod : (lod.max_lod < l ? lod.max_lod : l);  // std::clamp
  const I64 normal = (rho2 >= std::numeric_limits<double>::min()) & (rho2 <= std::numeric_limits<double>::max());
  if (normal[0] & normal[1] & normal[2] & normal[3]) {  // nearly always: one store
    std::memcpy(lambda, &l, sizeof l);
    return;
  }
  for (int m = 0; m < 4; ++m) lambda[m] = normal[m] ? l[m] : clamp_lod(unclamped_lod(f[k + m], width, height), lod);
}

// Four lookups' texels as offsets into their levels' texel arrays, and their bilinear weights
// (a nearest lookup uses o00 alone).
struct Taps {
  I32 o00, o10, o01, o11;
  F32 w00, w10, w01, w11;
};

// The taps of lookups at (u, v) into levels of the given sides (powers of two, repeat wrap),
// shifted by `half`: 0.5 for bilinear, 0 for nearest, per lane. False where a lane's texel
// coordinate is NaN or beyond 2^30 (texel_detail::clamp_to_int's range): the caller takes the
// scalar path for those samples.
[[gnu::always_inline]] inline bool repeat_pow2_taps(const F64& u, const F64& v, const I32& width, const I32& height,
                                                    const F64& half, Taps& t) {
  constexpr double kLimit = 1073741824.0;
  F64 w, h;
  to_doubles(width, w), to_doubles(height, h);
  const F64 x = u * w - half;
  const F64 y = v * h - half;
  const I64 inside = (x < kLimit) & (x > -kLimit) & (y < kLimit) & (y > -kLimit);
  if (!(inside[0] & inside[1] & inside[2] & inside[3])) return false;
  // floor lane by lane: one rounding instruction for the four where the CPU has one (AVX).
  F64 floor_x, floor_y;
  for (int k = 0; k < 4; ++k) floor_x[k] = std::floor(x[k]), floor_y[k] = std::floor(y[k]);
  const I32 fx = __builtin_convertvector(floor_x, I32), fy = __builtin_convertvector(floor_y, I32);
  const F32 a = __builtin_convertvector(x - floor_x, F32);
  const F32 b = __builtin_convertvector(y - floor_y, F32);
  const I32 mask_i = width - 1, mask_j = height - 1;
  const I32 i0 = fx & mask_i, i1 = (i0 + 1) & mask_i;
  const I32 row0 = (fy & mask_j) * width, row1 = (((fy & mask_j) + 1) & mask_j) * width;
  t.o00 = row0 + i0, t.o10 = row0 + i1, t.o01 = row1 + i0, t.o11 = row1 + i1;
  const F32 wa = 1.0f - a, wb = 1.0f - b;
  t.w00 = wa * wb, t.w10 = a * wb, t.w01 = wa * b, t.w11 = a * b;
  return true;
}

// A texel as four float lanes and back (glm::vec4 is four packed floats).
[[gnu::always_inline]] inline F32 lanes_of(const glm::vec4& texel) {
  F32 t;
  std::memcpy(&t, &texel, sizeof t);
  return t;
}
[[gnu::always_inline]] inline glm::vec4 vec4_of(const F32& t) {
  glm::vec4 v;
  std::memcpy(&v, &t, sizeof v);
  return v;
}

// Lane k's bilinear sum, in sample_bilinear's order, one texel's channels at a time.
[[gnu::always_inline]] inline F32 bilinear(const glm::vec4* texels, const Taps& t, int k) {
  return t.w00[k] * lanes_of(texels[t.o00[k]]) + t.w10[k] * lanes_of(texels[t.o10[k]]) +
         t.w01[k] * lanes_of(texels[t.o01[k]]) + t.w11[k] * lanes_of(texels[t.o11[k]]);
}

}  // namespace cgw::texel_lanes
