// The z-buffer's depth test along one span of one row, for float32 keys (the default format),
// in blocks of 8 pixels aligned to the row's start: every block is one pass of vector code,
// lanes outside the span masked off, so a short span (about 17 pixels on the large soups) has
// no scalar prologue or tail. Lanes outside the span write back what they read: only the band's
// own thread touches its rows while it draws. The same arithmetic as the scalar test (plane in
// double, no fused multiply-add, rounded once, depth_wins), so the same bits.
#pragma once

#include <cstdint>
#include <cstring>

#include "raster/sampling.h"

namespace cgw::zbuffer_span {

constexpr int kLanes = 8;
using V8d = double __attribute__((vector_size(64)));
using V8f = float __attribute__((vector_size(32)));
using V8i = std::int32_t __attribute__((vector_size(32)));
using V8u = std::uint32_t __attribute__((vector_size(32)));

// Depth writes and ties, -1 per lane per event, summed across the lanes once per polygon rather
// than once per span (a polygon's band has far fewer than 2^31 blocks per lane).
struct Tally {
  V8i writes = {}, ties = {};
  std::uint32_t scalar_writes = 0, scalar_ties = 0;
  std::uint64_t total_writes() const { return total(writes) + scalar_writes; }
  std::uint64_t total_ties() const { return total(ties) + scalar_ties; }

 private:
  static std::uint64_t total(const V8i& v) {
    std::uint64_t sum = 0;
    for (int l = 0; l < kLanes; ++l) sum += static_cast<std::uint32_t>(-v[l]);
    return sum;
  }
};

// Pixels [begin, end) of a row `width` wide; depth_row etc. point at the row's pixel 0.
[[gnu::always_inline]] inline void test_span_float32(double dzdx, double row_depth, int begin,
                                                     int end, int width, PolygonId id,
                                                     float* depth_row, PolygonId* id_row,
                                                     std::uint32_t* complexity_row, Tally& n) {
  const V8i lane = {0, 1, 2, 3, 4, 5, 6, 7};
  const V8d centre = {0.5, 1.5, 2.5, 3.5, 4.5, 5.5, 6.5, 7.5};
  int b = begin - begin % kLanes;
  for (; b < end && b + kLanes <= width; b += kLanes) {
    const V8d x = static_cast<double>(b) + centre;  // i + 0.5, exact
    const V8f z = __builtin_convertvector(dzdx * x + row_depth, V8f);
    V8f stored;
    V8u stored_id, count;
    std::memcpy(&stored, depth_row + b, sizeof stored);
    std::memcpy(&stored_id, id_row + b, sizeof stored_id);
    std::memcpy(&count, complexity_row + b, sizeof count);
    const V8i i = b + lane;
    const V8i in = (i >= begin) & (i < end);
    const V8i tie = z == stored;
    const V8u ids = V8u{} + id;
    const V8i wins = in & ((z < stored) | (tie & (ids < stored_id)));
    n.ties += in & tie;
    n.writes += wins;
    count -= reinterpret_cast<const V8u&>(in);
    const V8f new_depth = wins ? z : stored;
    const V8u new_id = wins ? ids : stored_id;
    std::memcpy(depth_row + b, &new_depth, sizeof new_depth);
    std::memcpy(id_row + b, &new_id, sizeof new_id);
    std::memcpy(complexity_row + b, &count, sizeof count);
  }
  // A block past the row's end (width not a multiple of 8): pixel by pixel.
  for (int i = b > begin ? b : begin; i < end; ++i) {
    const float z = static_cast<float>(dzdx * (i + 0.5) + row_depth);
    const float stored = depth_row[i];
    const PolygonId stored_id = id_row[i];
    ++complexity_row[i];
    n.scalar_ties += z == stored;
    const bool wins = depth_wins(z, id, stored, stored_id);
    depth_row[i] = wins ? z : stored;
    id_row[i] = wins ? id : stored_id;
    n.scalar_writes += wins;
  }
}

}  // namespace cgw::zbuffer_span
