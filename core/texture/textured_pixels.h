// The loop every textured frame runs, ours and the peers' (OpenImageIO) alike, so that they time
// the same work and differ only in the lookup:
//   1. rows are handed out in chunks from a counter to `threads` threads (the rows near the
//      horizon cost most, so fixed bands would leave one thread idle),
//   2. each pixel that sees a textured polygon gets its footprint (pixel_footprint),
//   3. visit(thread, pixel index, polygon id, footprint) does the lookup and writes the pixel;
//      each pixel is visited by one thread only.
// The calling thread checks for cancellation once per chunk and stops the others when asked.
#pragma once

#include <algorithm>
#include <atomic>
#include <optional>
#include <vector>

#include "common/bands.h"
#include "common/cancel.h"
#include "texture/textured_render.h"

namespace cgw {

inline constexpr int kTexturedRowsPerChunk = 4;

template <typename Visit>
void for_each_textured_pixel(const VisibilityFrame& visible, const std::vector<std::optional<SurfaceMapping>>& mappings,
                             Derivatives derivatives, int threads, Visit&& visit) {
  threads = std::clamp(threads, 1, kMaxTextureThreads);
  const int width = visible.width, height = visible.height;
  std::atomic<int> next_row{0};
  run_on_threads(threads, [&](int t) {
    for (int row0; (row0 = next_row.fetch_add(kTexturedRowsPerChunk)) < height;) {
      if (t == threads - 1) {
        try {
          throw_if_cancelled();
        } catch (const Cancelled&) {
          next_row = height;
          throw;
        }
      }
      for (int j = row0; j < std::min(row0 + kTexturedRowsPerChunk, height); ++j) {
        for (int i = 0; i < width; ++i) {
          const std::size_t k = std::size_t(j) * std::size_t(width) + std::size_t(i);
          const PolygonId id = visible.ids[k];
          if (id == kBackgroundId || !mappings[id]) continue;
          const std::optional<Footprint> fp = pixel_footprint(*mappings[id], i, j, derivatives);
          if (fp) visit(t, k, id, *fp);
        }
      }
    }
  });
}

}  // namespace cgw
