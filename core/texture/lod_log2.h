// log2 for levels of detail, written out so that it vectorises: the mip filters take the LOD of
// four samples at once (mip_sampling.cpp), and std::log2 is a library call that does not. The
// scalar lod_log2() and the four-lane one give the same bits, because both evaluate
// lod_log2_detail::log2_normal() below with the same operations in the same order.
//
// x = m 2^e with m in [sqrt(1/2), sqrt(2)); log2 m = (2 / ln 2) atanh(s), s = (m - 1) / (m + 1),
// |s| <= 0.1716, by its series s + s^3/3 + s^5/5 + ... to s^21 (the next term is below 2^-56 of
// the sum). Within a few units in the last place of std::log2; exact (e) at powers of two, so
// the level boundaries at whole and half LODs (rho^2 = 2^k) fall where they should.
#pragma once

#include <bit>
#include <cstdint>
#include <limits>

namespace cgw {
namespace lod_log2_detail {

inline constexpr double kSqrt2 = 1.4142135623730951;
inline constexpr std::uint64_t kMantissaBits = (std::uint64_t(1) << 52) - 1;
inline constexpr std::uint64_t kExponentOfOne = std::uint64_t(1023) << 52;

// 2 / ((2k + 1) ln 2) for k = 0..10, rounded to double.
inline constexpr double kSeries[11] = {
    2.8853900817779268,  0.9617966939259757,  0.5770780163555853, 0.41219858311113244,
    0.3205988979753252,  0.2623081892525388,  0.2219530832136867, 0.19235933878519512,
    0.16972882833987804, 0.15186263588304877, 0.1373995277037108};

// The series part, for T = double or a GCC vector of doubles: m already in [sqrt(1/2), sqrt(2)).
// (Out through a reference: a 32-byte vector returned by value has no fixed ABI without AVX.)
template <typename T>
[[gnu::always_inline]] inline void log2_of_reduced(const T& m, T& log2_m) {
  const T s = (m - 1.0) / (m + 1.0);
  // Estrin's scheme: the same sum as Horner's in a third of the dependent steps.
  const T z = s * s, z2 = z * z, z4 = z2 * z2, z8 = z4 * z4;
  const T q0 = z * kSeries[1] + kSeries[0], q1 = z * kSeries[3] + kSeries[2];
  const T q2 = z * kSeries[5] + kSeries[4], q3 = z * kSeries[7] + kSeries[6];
  const T q4 = z * kSeries[9] + kSeries[8];
  const T r0 = z2 * q1 + q0, r1 = z2 * q3 + q2, r2 = z2 * kSeries[10] + q4;
  const T p = z8 * r2 + (z4 * r1 + r0);
  log2_m = s * p;
}

// x positive, normal and finite.
inline double log2_normal(double x) {
  const std::uint64_t bits = std::bit_cast<std::uint64_t>(x);
  int e = static_cast<int>(bits >> 52) - 1023;
  double m = std::bit_cast<double>((bits & kMantissaBits) | kExponentOfOne);
  if (m > kSqrt2) {
    m *= 0.5;
    e += 1;
  }
  double log2_m = 0.0;
  log2_of_reduced(m, log2_m);
  return static_cast<double>(e) + log2_m;
}

}  // namespace lod_log2_detail

// log2(x) for any double: -infinity at 0 and below (a zero footprint), NaN for NaN, +infinity
// at +infinity; subnormals are scaled into range first.
inline double lod_log2(double x) {
  if (x >= std::numeric_limits<double>::min() && x <= std::numeric_limits<double>::max()) {
    return lod_log2_detail::log2_normal(x);
  }
  if (x != x) return x;
  if (x <= 0.0) return -std::numeric_limits<double>::infinity();
  if (x > 1.0) return x;  // +infinity
  return lod_log2_detail::log2_normal(x * 0x1p54) - 54.0;
}

}  // namespace cgw
