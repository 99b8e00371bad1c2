// The loop every textured frame runs, ours and the peers' (OpenImageIO) alike, so that they time
// the same work and differ only in the lookup:
//   1. rows are handed out in chunks from a counter to `threads` threads (the rows near the
//      horizon cost most, so fixed bands would leave one thread idle),
//   2. along a row, each run of pixels that see the same textured polygon gets its footprints
//      (pixel_footprint) into the thread's buffer first,
//   3. visit(thread, index of the run's first pixel, polygon id, footprints) then looks the run
//      up and writes its pixels; each pixel is in one run of one thread.
// Runs let a filter set up all of a run's samples before reading texels, so that the reads of
// neighbouring samples overlap instead of each waiting on its own LOD (TextureFilter::sample_run).
// The threads are the process's kept helpers (common/helper_threads.h): a thread started per
// frame can wait a time slice before it runs on a busy machine, and the frame waits for it. The
// calling thread checks for cancellation once per chunk and stops the others when asked.
#pragma once

#include <algorithm>
#include <atomic>
#include <cstring>
#include <exception>
#include <optional>
#include <thread>
#include <vector>

#include "common/cancel.h"
#include "common/helper_threads.h"
#include "shading/surface_buffer.h"
#include "texture/textured_render.h"

namespace cgw {

inline constexpr int kTexturedRowsPerChunk = 4;

// The first i' >= i with ids[i'] != id, or end: sixteen ids at a time (four 16-byte compares,
// which every x86-64 has, ORed into one test: the sky and long runs go by in few steps), then
// four, then one at a time.
inline int run_end(const PolygonId* ids, int i, int end, PolygonId id) {
  using Ids = PolygonId __attribute__((vector_size(16)));
  using Halves = std::uint64_t __attribute__((vector_size(16)));
  const Ids same = Ids{} + id;
  for (; i + 16 <= end; i += 16) {
    Ids a, b, c, d;
    std::memcpy(&a, ids + i, sizeof a), std::memcpy(&b, ids + i + 4, sizeof b);
    std::memcpy(&c, ids + i + 8, sizeof c), std::memcpy(&d, ids + i + 12, sizeof d);
    const Ids any = (a ^ same) | (b ^ same) | (c ^ same) | (d ^ same);
    const Halves differ = __builtin_bit_cast(Halves, any);
    if ((differ[0] | differ[1]) != 0) break;
  }
  for (; i + 4 <= end; i += 4) {
    Ids four;
    std::memcpy(&four, ids + i, sizeof four);
    const Halves differ = __builtin_bit_cast(Halves, four ^ same);
    if ((differ[0] | differ[1]) != 0) break;
  }
  while (i < end && ids[i] == id) ++i;
  return i;
}

// The threads' skeleton of both loops below: rows in chunks from a counter, row(thread, j,
// thread's footprint buffer) for each; the caller's Cancelled is thrown after every thread has
// stopped.
template <typename VisitRow>
void for_each_textured_row(int width, int height, int threads, VisitRow&& row) {
  threads = std::clamp(threads, 1, kMaxTextureThreads);
  std::vector<FootprintBuffer> buffers(static_cast<std::size_t>(threads),
                                       FootprintBuffer(static_cast<std::size_t>(width)));
  std::atomic<int> next_row{0}, next_slot{0};
  const std::thread::id caller = std::this_thread::get_id();
  std::exception_ptr failure;
  run_with_helpers(threads - 1, [&] {
    const int t = next_slot.fetch_add(1);  // at most `threads` calls: one buffer each
    FootprintBuffer& footprints = buffers[static_cast<std::size_t>(t)];
    for (int row0; (row0 = next_row.fetch_add(kTexturedRowsPerChunk)) < height;) {
      if (std::this_thread::get_id() == caller) {  // the cancel flag is the caller's (cancel.h)
        try {
          throw_if_cancelled();
        } catch (const Cancelled&) {
          next_row = height;
          failure = std::current_exception();
          return;
        }
      }
      for (int j = row0; j < std::min(row0 + kTexturedRowsPerChunk, height); ++j)
        row(t, j, footprints);
    }
  });
  if (failure) std::rethrow_exception(failure);
}

template <typename VisitRun>
void for_each_textured_run(const VisibilityFrame& visible,
                           const std::vector<std::optional<SurfaceMapping>>& mappings,
                           Derivatives derivatives, int threads, VisitRun&& visit) {
  const int width = visible.width, height = visible.height;
  for_each_textured_row(width, height, threads, [&](int t, int j, FootprintBuffer& footprints) {
    const std::size_t row = std::size_t(j) * std::size_t(width);
    for (int i = 0; i < width;) {
      const PolygonId id = visible.ids[row + std::size_t(i)];
      if (id == kBackgroundId || !mappings[id]) {  // the run of untextured pixels
        i = run_end(visible.ids.data() + row, i, width, id);
        continue;
      }
      // The run: pixels from i on that see `id` and have a footprint.
      const int first = i;
      std::size_t n = 0;
      if (derivatives == Derivatives::analytic) {
        const int end = run_end(visible.ids.data() + row, i, width, id);
        n = mappings[id]->row_footprints(i, j + 0.5, std::size_t(end - i), footprints);
        i += static_cast<int>(n);
      } else {
        for (; i < width && visible.ids[row + std::size_t(i)] == id; ++i) {
          const std::optional<Footprint> fp =
              pixel_footprint(*mappings[id], i, j, height, derivatives);
          if (!fp) break;
          footprints.set(n++, *fp);
        }
      }
      if (n > 0) visit(t, row + std::size_t(first), id, footprints.run(n));
      if (i < width && visible.ids[row + std::size_t(i)] == id)
        ++i;  // the pixel without a footprint
    }
  });
}

// The same runs, their footprints read from a surface buffer (shading/surface_buffer.h) rather
// than computed: `textured[id]` says which polygons are textured.
template <typename VisitRun>
void for_each_surface_run(const SurfaceBuffer& surface, const std::vector<char>& textured,
                          int threads, VisitRun&& visit) {
  const int width = surface.width, height = surface.height;
  for_each_textured_row(width, height, threads, [&](int t, int j, FootprintBuffer&) {
    const std::size_t row = std::size_t(j) * std::size_t(width);
    for (int i = 0; i < width;) {
      const PolygonId id = surface.ids[row + std::size_t(i)];
      const int end = run_end(surface.ids.data() + row, i, width, id);
      if (id == kBackgroundId || !textured[id]) {
        i = end;
        continue;
      }
      while (i < end) {  // the pixels with a footprint, in runs
        for (; i < end && !surface.has_footprint(row + std::size_t(i)); ++i) {
        }
        const int first = i;
        for (; i < end && surface.has_footprint(row + std::size_t(i)); ++i) {
        }
        if (i > first) {
          visit(t, row + std::size_t(first), id,
                surface.footprints(row + std::size_t(first), std::size_t(i - first)));
        }
      }
    }
  });
}

}  // namespace cgw
