// The operations of texel_lanes.h, generic in the lane count N, in namespace
// cgw::CGW_LANES_NAMESPACE: included twice by texel_lanes.h (see there), so no include guard,
// and nothing here but the operations.

namespace cgw::CGW_LANES_NAMESPACE {

using texel_lanes::Channels;
using texel_lanes::Lanes;
using texel_lanes::lanes_of;
using texel_lanes::TapsOf;

// Ints as doubles: lane by lane for four, one vcvtdq2pd under AVX (GCC 12 splits
// __builtin_convertvector from four ints to four doubles into halves); for eight,
// __builtin_convertvector, one vcvtdq2pd under AVX-512 (lane by lane became eight conversions).
template <int N>
[[gnu::always_inline]] inline void to_doubles(const typename Lanes<N>::I32& i,
                                              typename Lanes<N>::F64& d) {
  if constexpr (N == 4) {
    for (int k = 0; k < N; ++k) d[k] = static_cast<double>(i[k]);
  } else {
    d = __builtin_convertvector(i, typename Lanes<N>::F64);
  }
}

// Whether every lane of a comparison's result is true, one branch rather than one per lane: the
// halves ANDed down to one lane, or for eight lanes under AVX-512 the lanes' sign bits as one
// mask register (the halves went through the stack there: a 64-byte store read back as two
// 32-byte loads, where the profile showed the loads waiting).
template <typename Mask>
[[gnu::always_inline]] inline bool all_lanes(const Mask& m) {
  using Lane = std::remove_cvref_t<decltype(m[0])>;
#ifdef CGW_LANES_AVX512
  if constexpr (sizeof m == 64 && sizeof(Lane) == 8) {
    return _mm512_movepi64_mask(reinterpret_cast<__m512i>(m)) == 0xFF;
  } else if constexpr (sizeof m == 32 && sizeof(Lane) == 4) {
    return _mm256_movepi32_mask(reinterpret_cast<__m256i>(m)) == 0xFF;
  }
#endif
  if constexpr (sizeof m == sizeof(Lane)) {
    return m[0] != 0;
  } else {
    typedef Lane Half __attribute__((vector_size(sizeof m / 2)));
    Half low, high;
    std::memcpy(&low, &m, sizeof low);
    std::memcpy(&high, reinterpret_cast<const char*>(&m) + sizeof low, sizeof high);
    return all_lanes(low & high);
  }
}

// std::floor and std::ceil of every lane where |x| < 2^51 (anything in other lanes: the callers
// select those away). Four lanes become one vroundpd. GCC 12 does not find vrndscalepd for eight
// and rounds them one at a time, so eight lanes round to nearest by adding and taking away
// 1.5 * 2^52 (exact in that range), then step down (up) where that went above (below) x.
template <int N>
[[gnu::always_inline]] inline void floor_lanes(const typename Lanes<N>::F64& x,
                                               typename Lanes<N>::F64& out) {
  if constexpr (N == 4) {
    for (int k = 0; k < N; ++k) out[k] = std::floor(x[k]);
  } else {
    constexpr double kRound = 0x1.8p52;
    const typename Lanes<N>::F64 r = (x + kRound) - kRound;
    out = r > x ? r - 1.0 : r;
  }
}
template <int N>
[[gnu::always_inline]] inline void ceil_lanes(const typename Lanes<N>::F64& x,
                                              typename Lanes<N>::F64& out) {
  if constexpr (N == 4) {
    for (int k = 0; k < N; ++k) out[k] = std::ceil(x[k]);
  } else {
    constexpr double kRound = 0x1.8p52;
    const typename Lanes<N>::F64 r = (x + kRound) - kRound;
    out = r < x ? r + 1.0 : r;
  }
}

// lod_log2_detail::log2_normal for positive, normal, finite lanes (garbage in any other).
template <int N>
[[gnu::always_inline]] inline void log2_normal(const typename Lanes<N>::F64& x,
                                               typename Lanes<N>::F64& log2_x) {
  using namespace lod_log2_detail;
  using F64 = typename Lanes<N>::F64;
  using I64 = typename Lanes<N>::I64;
  using I32 = typename Lanes<N>::I32;
  const I64 bits = __builtin_bit_cast(I64, x);
  const F64 mantissa =
      __builtin_bit_cast(F64, (bits & std::int64_t(kMantissaBits)) | std::int64_t(kExponentOfOne));
  const I64 big = mantissa > kSqrt2;  // -1 where m is halved and e raised by one, else 0
  const F64 m = big ? mantissa * 0.5 : mantissa;
  const I32 e = __builtin_convertvector((bits >> 52) - 1023 - big, I32);
  F64 log2_m;
  log2_of_reduced(m, log2_m);
  F64 e_double;
  to_doubles<N>(e, e_double);
  log2_x = e_double + log2_m;
}

// N doubles from `from`, as lanes.
template <typename F64Lanes>
[[gnu::always_inline]] inline void load(const double* from, F64Lanes& lanes) {
  std::memcpy(&lanes, from, sizeof lanes);
}

// Lanes into N doubles at `to`.
template <typename F64Lanes>
[[gnu::always_inline]] inline void store(double* to, const F64Lanes& lanes) {
  std::memcpy(to, &lanes, sizeof lanes);
}

// The texture coordinates of footprints k..k+N-1 of the run, as lanes.
template <typename F64Lanes>
[[gnu::always_inline]] inline void uv_lanes(const FootprintRun& f, std::size_t k, F64Lanes& u,
                                            F64Lanes& v) {
  load(f.u + k, u), load(f.v + k, v);
}

// clamp_lod(unclamped_lod(f[k + m], width, height), lod) for m < N into lambda[m].
template <int N>
[[gnu::always_inline]] inline void clamped_lods(const FootprintRun& f, std::size_t k, int width,
                                                int height, const LodOptions& lod, double* lambda) {
  using F64 = typename Lanes<N>::F64;
  using I64 = typename Lanes<N>::I64;
  const double w = width, h = height;  // texel_axes: duv * (width, height)
  F64 xu, xv, yu, yv;
  load(f.du_dx + k, xu), load(f.dv_dx + k, xv), load(f.du_dy + k, yu), load(f.dv_dy + k, yv);
  xu *= w, xv *= h, yu *= w, yv *= h;
  const F64 dx = xu * xu + xv * xv, dy = yu * yu + yv * yv;  // glm::dot's order
  const F64 rho2 = dx < dy ? dy : dx;                        // std::max
  F64 log2_rho2;
  log2_normal<N>(rho2, log2_rho2);
  F64 l = 0.5 * log2_rho2 + lod.bias;
  l = l < lod.min_lod ? lod.min_lod : (lod.max_lod < l ? lod.max_lod : l);  // std::clamp
  const I64 normal =
      (rho2 >= std::numeric_limits<double>::min()) & (rho2 <= std::numeric_limits<double>::max());
  if (all_lanes(normal)) {  // nearly always: one store
    std::memcpy(lambda, &l, sizeof l);
    return;
  }
  for (int m = 0; m < N; ++m)
    lambda[m] = normal[m] ? l[m] : clamp_lod(unclamped_lod(f[k + m], width, height), lod);
}

// The taps of lookups at (u, v) into levels of the given sides (powers of two, repeat wrap),
// shifted by `half`: 0.5 for bilinear, 0 for nearest, per lane. False where a lane's texel
// coordinate is NaN or beyond 2^30 (texel_detail::clamp_to_int's range): the caller takes the
// scalar path for those samples.
template <int N>
[[gnu::always_inline]] inline bool repeat_pow2_taps(const typename Lanes<N>::F64& u,
                                                    const typename Lanes<N>::F64& v,
                                                    const typename Lanes<N>::I32& width,
                                                    const typename Lanes<N>::I32& height,
                                                    const typename Lanes<N>::F64& half,
                                                    TapsOf<N>& t) {
  using F64 = typename Lanes<N>::F64;
  using I64 = typename Lanes<N>::I64;
  using I32 = typename Lanes<N>::I32;
  using F32 = typename Lanes<N>::F32;
  constexpr double kLimit = 1073741824.0;
  F64 w, h;
  to_doubles<N>(width, w), to_doubles<N>(height, h);
  const F64 x = u * w - half;
  const F64 y = v * h - half;
  const I64 inside = (x < kLimit) & (x > -kLimit) & (y < kLimit) & (y > -kLimit);
  if (!all_lanes(inside)) return false;
  F64 floor_x, floor_y;
  floor_lanes<N>(x, floor_x), floor_lanes<N>(y, floor_y);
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

// Lane k's bilinear sum, in sample_bilinear's order, one texel's channels at a time.
template <int N>
[[gnu::always_inline]] inline Channels bilinear(const glm::vec4* texels, const TapsOf<N>& t,
                                                int k) {
  return t.w00[k] * lanes_of(texels[t.o00[k]]) + t.w10[k] * lanes_of(texels[t.o10[k]]) +
         t.w01[k] * lanes_of(texels[t.o01[k]]) + t.w11[k] * lanes_of(texels[t.o11[k]]);
}

}  // namespace cgw::CGW_LANES_NAMESPACE
