// Z-buffer (the course's point sorting, one polygon at a time):
//  1. clear the depth buffer to "far" and the frame buffer to the background;
//  2. for each polygon, for each pixel whose centre it covers (fill rule: raster/sampling.h),
//     compute the polygon's depth d at the pixel centre from its plane;
//  3. if d is nearer than the stored depth (tie: lower id), store d and the polygon's id.
// The plane is evaluated in double and rounded once into the chosen depth format
// (raster/depth_format.h); low-precision formats lose depth order where surfaces are closer
// than one depth step, which is the measured z-fighting of docs/visibility.md.
// Trace: every fragment in drawing order, with its stored depth and whether it was written.
// A traced run also counts the depth writes at each pixel (the pixel counter `depth_writes`),
// whether or not the trace keeps every step: a heat map needs the counts, not the steps.
#include <algorithm>
#include <array>
#include <atomic>
#include <exception>
#include <limits>
#include <memory>
#include <mutex>
#include <type_traits>

#include "common/cancel.h"
#include "common/helper_threads.h"
#include "common/vector_clones.h"
#include "raster/depth_format.h"
#include "raster/edge_stepper.h"
#include "visibility/registry.h"
#include "visibility/zbuffer_bins.h"
#include "visibility/zbuffer_schedule.h"
#include "visibility/zbuffer_span.h"

namespace cgw {
namespace {

struct DrawCounts {
  std::uint64_t fragments = 0, depth_writes = 0, depth_ties = 0;
  DrawCounts& operator+=(const DrawCounts& o) {
    fragments += o.fragments, depth_writes += o.depth_writes, depth_ties += o.depth_ties;
    return *this;
  }
};

// The depth test along one span [begin, end) of one row, without a branch, so that the compiler
// turns it into vector code (inlined into the functions compiled for AVX2 and for the
// baseline). Exactly the scalar test: the plane at each pixel centre as the rows compute it (no
// fused multiply-add, since "avx2" does not enable FMA), rounded once, then depth_wins.
// Float32 (the default) takes the blocks of zbuffer_span.h instead, same bits.
template <typename Format>
[[gnu::always_inline]] inline void test_span(double dzdx, double row_depth, int begin, int end,
                                             int width, PolygonId id,
                                             typename Format::Key* depth_row, PolygonId* id_row,
                                             std::uint32_t* complexity_row, DrawCounts& n,
                                             zbuffer_span::Tally& tally) {
  using Key = typename Format::Key;
  if constexpr (std::is_same_v<Format, Float32Depth>) {
    zbuffer_span::test_span_float32(dzdx, row_depth, begin, end, width, id, depth_row, id_row,
                                    complexity_row, tally);
    n.fragments += static_cast<std::uint64_t>(end - begin);
    return;
  }
  // 32-bit sums: a span is shorter than 2^31, and 64-bit lanes would halve the vector.
  std::uint32_t writes = 0, ties = 0;
  for (int i = begin; i < end; ++i) {
    const Key z = Format::encode(dzdx * (i + 0.5) + row_depth);
    const Key stored = depth_row[i];
    const PolygonId stored_id = id_row[i];
    ++complexity_row[i];
    ties += z == stored;  // the cleared value is never a fragment's depth
    const bool wins = depth_wins(z, id, stored, stored_id);  // the shared rule, if-converted
    depth_row[i] = wins ? z : stored;
    id_row[i] = wins ? id : stored_id;
    writes += wins;
  }
  n.fragments += static_cast<std::uint64_t>(end - begin);
  n.depth_writes += writes;
  n.depth_ties += ties;
}

// A band is at most this much depth, ids and counts (zbuffer_bins.h says why): 32 rows at
// 1024 wide, within a 512 KB L2 (this machine's is 1 MB). One thread, interleaved runs:
// 192 -> 384 KB took 1e5 px300 from 80 to 73 ms and 1e6 px300 from 790 to 720 (fewer copies
// and walker set-ups per triangle); 768 KB gained a little more there but lost 1e3 dc10.
constexpr std::size_t kBandBytes = 384 * 1024;

template <typename Format>
using DepthKey = typename Format::Key;

// Pointers to row j of the three per-pixel arrays.
template <typename Key>
struct Rows {
  Key* depth;
  PolygonId* ids;
  std::uint32_t* complexity;
};

template <typename Key>
Rows<Key> rows_at(int j, int width, Key* depth, VisibilityFrame& frame) {
  const std::size_t row = static_cast<std::size_t>(j) * static_cast<std::size_t>(width);
  return {depth + row, frame.ids.data() + row, frame.depth_complexity.data() + row};
}

// Steps 2 and 3 for a polygon of at most three edges (every triangle) on the rows
// [row_lo, row_hi) of its band: one span per row, nothing allocated, nothing thrown, so the
// whole walk is one vectorised function (vector_clones.h says why it must not throw).
template <typename Format>
CGW_VECTOR_CLONES void draw_small_polygon_rows(const BandPolygon& poly, int row_lo, int row_hi,
                                               int width, int height, DepthKey<Format>* depth,
                                               VisibilityFrame& frame,
                                               SmallPolygonSpanWalker& walker,
                                               DrawCounts& n) noexcept {
  const int j_begin = std::max(poly.row_begin, row_lo);
  const int j_end = std::min(poly.row_end, row_hi);
  // Crossings stepped exactly from row to row: the spans of covered_spans(), no division.
  // The walker is the band's, reset here: one of its own per polygon was zeroed first each
  // time (a `rep stos`, about 3 % of the time on the px300 soups).
  walker.reset(poly.edges, poly.edge_count, j_begin, height);
  zbuffer_span::Tally tally;
  for (int j = j_begin; j < j_end; ++j) {
    const PixelSpan span = walker.next_row(j, width);
    if (span.empty()) continue;
    const Rows<DepthKey<Format>> r = rows_at(j, width, depth, frame);
    test_span<Format>(poly.depth.dzdx, poly.depth.dzdy * (j + 0.5) + poly.depth.z0, span.begin,
                      span.end, width, poly.id, r.depth, r.ids, r.complexity, n, tally);
  }
  n.depth_writes += tally.total_writes();
  n.depth_ties += tally.total_ties();
}

// One span of a polygon with more edges, vectorised the same way.
template <typename Format>
CGW_VECTOR_CLONES void draw_span(const DepthPlane& plane, double row_depth, PixelSpan span,
                                 int width, PolygonId id, Rows<DepthKey<Format>> r,
                                 DrawCounts& n) noexcept {
  zbuffer_span::Tally tally;
  test_span<Format>(plane.dzdx, row_depth, span.begin, span.end, width, id, r.depth, r.ids,
                    r.complexity, n, tally);
  n.depth_writes += tally.total_writes();
  n.depth_ties += tally.total_ties();
}

// Steps 2 and 3 for any polygon on the rows [row_lo, row_hi) of its band, with the general
// walker (any number of edges, several spans per row); traced, fragment by fragment in order.
template <typename Format, bool kTraced>
void draw_polygon_rows(const BandPolygon& poly, int row_lo, int row_hi, const ScreenScene& scene,
                       VisibilityFrame& frame, DepthKey<Format>* depth, Trace* trace,
                       std::uint32_t* writes, PolygonSpanWalker& walker,
                       std::vector<PixelSpan>& spans, DrawCounts& n) {
  using Key = DepthKey<Format>;
  const int j_begin = std::max(poly.row_begin, row_lo);
  const int j_end = std::min(poly.row_end, row_hi);
  const std::vector<RasterEdge> small_edges(poly.edges,
                                            poly.edges + (poly.many_edges ? 0 : poly.edge_count));
  walker.reset(poly.many_edges != nullptr ? *poly.many_edges : small_edges, j_begin,
               scene.height());
  for (int j = j_begin; j < j_end; ++j) {
    spans.clear();
    walker.next_row(j, scene.width(), spans);
    const double row_depth = poly.depth.dzdy * (j + 0.5) + poly.depth.z0;
    const Rows<Key> r = rows_at(j, scene.width(), depth, frame);
    for (const PixelSpan& span : spans) {
      if constexpr (!kTraced) {
        draw_span<Format>(poly.depth, row_depth, span, scene.width(), poly.id, r, n);
      } else {
        for (int i = span.begin; i < span.end; ++i) {
          const Key z = Format::encode(poly.depth.dzdx * (i + 0.5) + row_depth);
          ++r.complexity[i];
          ++n.fragments;
          n.depth_ties += z == r.depth[i];
          const bool wins = depth_wins(z, poly.id, r.depth[i], r.ids[i]);
          if (wins) {
            r.depth[i] = z;
            r.ids[i] = poly.id;
            ++n.depth_writes;
            ++writes[static_cast<std::size_t>(j) * static_cast<std::size_t>(scene.width()) +
                     static_cast<std::size_t>(i)];
          }
          trace->record({{"step", "fragment"},
                         {"id", poly.id},
                         {"x", i},
                         {"y", j},
                         {"z", Format::decode(z)},
                         {"written", wins}});
        }
      }
    }
  }
}

// Band b of the current chunk: its polygons in id order, so a band gets the same answer
// whichever thread draws it and in whatever order the bands are drawn.
// kTraced is a template parameter so that the untraced loop has no trace code in it at all.
template <typename Format, bool kTraced>
void draw_band(const ScreenScene& scene, const BandBins& bins, int b, VisibilityFrame& frame,
               DepthKey<Format>* depth, Trace* trace, std::uint32_t* writes, DrawCounts& n) {
  PolygonSpanWalker walker;
  SmallPolygonSpanWalker small_walker;
  std::vector<PixelSpan> spans;
  const int row_lo = bins.row_begin(b), row_hi = bins.row_end(b);
  for (int part = 0; part < bins.parts(); ++part) {
    for (const BandPolygon& poly : bins.band(part, b)) {
      throw_if_cancelled();
      if (!kTraced && poly.many_edges == nullptr) {
        draw_small_polygon_rows<Format>(poly, row_lo, row_hi, scene.width(), scene.height(), depth,
                                        frame, small_walker, n);
      } else {
        draw_polygon_rows<Format, kTraced>(poly, row_lo, row_hi, scene, frame, depth, trace, writes,
                                           walker, spans, n);
      }
    }
  }
}

// The frame's pixels [lo, hi) once drawn: the keys decoded into depths (the background's
// depth where nothing was drawn); returns how many were covered.
template <typename Format>
std::uint64_t finish_rows(VisibilityFrame& frame, const DepthKey<Format>* depth, std::size_t lo,
                          std::size_t hi) {
  const PolygonId* ids = frame.ids.data();
  float* out = frame.depth.data();
  std::uint64_t covered = 0;
  for (std::size_t k = lo; k < hi; ++k) {
    const bool hit = ids[k] != kBackgroundId;
    covered += hit;
    out[k] = hit ? Format::decode(depth[k]) : 1.0f;  // the frame's background depth
  }
  return covered;
}

template <typename Format>
VisibilityFrame draw_polygons(const ScreenScene& scene, int threads, Trace* trace) {
  using Key = typename Format::Key;
  // Float32 keys are the frame's own depths, so they are tested in place; other formats keep a
  // buffer of keys and decode it at the end. Either is cleared to the largest key with the
  // background id (every fragment is nearer than that), band by band on the threads, when the
  // first chunk draws the band; the last chunk's band decodes it and counts its covered pixels.
  // The frame itself is allocated by the schedule's first item, while the first chunk is binned.
  constexpr bool kInPlace = std::is_same_v<Format, Float32Depth>;
  VisibilityFrame frame;
  std::unique_ptr<Key[]> keys;
  Key* depth = nullptr;
  const auto prepare = [&] {
    frame = VisibilityFrame(scene.width(), scene.height());
    if (tracing(trace))
      frame.pixel_counters.push_back(
          {"depth_writes", std::vector<std::uint32_t>(frame.pixel_count(), 0)});
    if constexpr (kInPlace) {
      depth = frame.depth.data();
    } else {
      keys.reset(new Key[frame.pixel_count()]);
      depth = keys.get();
    }
  };
  // A trace is one sequence of steps, polygon after polygon: one band, one thread.
  const std::size_t row_bytes = static_cast<std::size_t>(std::max(scene.width(), 1)) *
                                (sizeof(Key) + sizeof(PolygonId) + sizeof(std::uint32_t));
  const int band_rows = tracing(trace)
                            ? scene.height()
                            : static_cast<int>(std::max<std::size_t>(kBandBytes / row_bytes, 1));
  const int workers = tracing(trace) ? 1 : std::clamp(threads, 1, std::max(scene.height(), 1));
  // Bins and bands on `workers` threads (zbuffer_schedule.h): the calling thread and helpers
  // kept from frame to frame (helper_threads.h says why no thread is started per frame).
  ZBufferSchedule schedule(scene, band_rows, workers);
  std::mutex counts_mutex;
  DrawCounts total;
  std::uint64_t covered = 0;
  const std::size_t width = static_cast<std::size_t>(scene.width());
  std::atomic<int> next_worker{0};
  run_with_helpers(workers - 1, [&] {
    DrawCounts n;  // local: threads adding to neighbouring counters would share a cache line
    std::uint64_t covered_here = 0;
    const int me = next_worker++;
    for (ZBufferWork w = schedule.take(me); w.kind != ZBufferWork::Kind::done;
         w = schedule.take(me)) {
      try {
        BandBins& bins = schedule.bins(w.slot);
        if (w.kind == ZBufferWork::Kind::prepare) {
          prepare();
        } else if (w.kind == ZBufferWork::Kind::fill) {
          bins.fill_share(w.index);
        } else {
          const int b = w.index;
          const std::size_t lo = static_cast<std::size_t>(bins.row_begin(b)) * width;
          const std::size_t hi = static_cast<std::size_t>(bins.row_end(b)) * width;
          if (w.first_chunk) std::fill(depth + lo, depth + hi, std::numeric_limits<Key>::max());
          if (tracing(trace)) {
            draw_band<Format, true>(scene, bins, b, frame, depth, trace,
                                    frame.pixel_counters.front().values.data(), n);
          } else {
            draw_band<Format, false>(scene, bins, b, frame, depth, nullptr, nullptr, n);
          }
          if (w.last_chunk) covered_here += finish_rows<Format>(frame, depth, lo, hi);
        }
        schedule.complete(w);
      } catch (...) {
        schedule.fail(std::current_exception());
      }
    }
    const std::lock_guard lock(counts_mutex);
    total += n;
    covered += covered_here;
  });
  schedule.rethrow_if_failed();
  const auto [fragments, depth_writes, depth_ties] = total;
  const double per_pixel = covered > 0 ? 1.0 / static_cast<double>(covered) : 0.0;
  CounterSet& c = frame.counters;
  c.set("visibility/fragments", static_cast<double>(fragments));
  c.set("visibility/depth_tests", static_cast<double>(fragments));
  c.set("visibility/depth_writes", static_cast<double>(depth_writes));
  c.set("visibility/depth_ties", static_cast<double>(depth_ties));
  c.set("visibility/depth_complexity", static_cast<double>(fragments) * per_pixel);
  c.set("visibility/overdraw", static_cast<double>(depth_writes) * per_pixel);
  // The depth and id buffers, and the bins' storage (about 2^17 polygon copies at most: one set
  // of bins, or two of half a chunk each).
  c.set("visibility/memory_bytes",
        static_cast<double>(frame.pixel_count() * (sizeof(Key) + sizeof(PolygonId)) +
                            schedule.storage_bytes()));
  return frame;
}

class ZBuffer final : public VisibilityAlgorithm {
 public:
  ZBuffer(DepthFormat format, int threads) : format_(format), threads_(threads) {}
  VisibilityFrame run(const ScreenScene& scene, Trace* trace) const override {
    switch (format_) {
      case DepthFormat::fixed24:
        return draw_polygons<FixedDepth<24>>(scene, threads_, trace);
      case DepthFormat::fixed16:
        return draw_polygons<FixedDepth<16>>(scene, threads_, trace);
      case DepthFormat::reversed:
        return draw_polygons<ReversedFloat32Depth>(scene, threads_, trace);
      case DepthFormat::float32:
        break;
    }
    return draw_polygons<Float32Depth>(scene, threads_, trace);
  }

 private:
  DepthFormat format_;
  int threads_;
};

}  // namespace

VisibilityAlgorithmInfo zbuffer_info() {
  VisibilityAlgorithmInfo info;
  info.name = "zbuffer";
  info.summary =
      "z-buffer: per-polygon rasterisation, a depth test per pixel centre in a chosen "
      "depth format";
  info.exact = false;  // depth is rounded to the buffer's format before it is compared
  info.options = {{"depth-format",
                   "how depth is stored: float32, fixed24/fixed16 (unsigned normalised integers), "
                   "reversed-z (1 - z as float32)",
                   "float32",
                   {"float32", "fixed24", "fixed16", "reversed-z"}},
                  {"threads",
                   "threads drawing horizontal bands of the image (same image for any count)",
                   "1",
                   {"1", "2", "4", "8"}}};
  info.create = [](const OptionValues& options) {
    return std::make_unique<ZBuffer>(*depth_format_from_string(options.at("depth-format")),
                                     std::stoi(options.at("threads")));
  };
  return info;
}

}  // namespace cgw
