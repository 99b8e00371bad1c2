// The z-buffer's polygons sorted into bands of rows (the binning step of tiled rasterisers such
// as llvmpipe, with bands of whole rows instead of tiles).
//
// Why: a band's depth, ids and counts are small enough to stay in the core's cache while every
// polygon over it is drawn. Drawn in one sweep over the image, polygons land at random places
// and each row of each one misses the cache; on a million triangles that was most of the time.
// Each band's polygons are copied into its bin with what the row walk needs, so that a band
// also reads its polygons in one sequential sweep. Bins take the scene a chunk at a time
// (kChunkEntries copies at most) and keep their storage from chunk to chunk, so memory stays
// bounded and is not page-faulted in again for every chunk. With several threads, each bins a
// consecutive share of the chunk, so binning is not a serial step.
#pragma once

#include <cstddef>
#include <vector>

#include "pipeline/screen_scene.h"
#include "raster/edge_stepper.h"

namespace cgw {

struct BandPolygon {
  BandPolygon() = default;
  // A band's copy of p, built in the bin's own storage by emplace_back rather than on the stack
  // and copied in.
  explicit BandPolygon(const ScreenPolygon& p);

  PolygonId id = kBackgroundId;
  int row_begin = 0, row_end = 0;  // the polygon's rows, not clipped to the band
  std::uint32_t edge_count = 0;
  DepthPlane depth;
  // A triangle's edges, copied; a polygon with more edges walks the scene's own.
  RasterEdge edges[SmallPolygonSpanWalker::kMaxEdges];
  const std::vector<RasterEdge>* many_edges = nullptr;
};

class BandBins {
 public:
  static constexpr std::size_t kChunkEntries = 1 << 17;  // copies per chunk (about 19 MB)

  // `parts` threads fill the bins of a chunk, each its own share of the polygons (parts >= 1);
  // a chunk holds at most `chunk_entries` copies.
  BandBins(int height, int band_rows, int parts = 1, std::size_t chunk_entries = kChunkEntries);
  int bands() const { return bands_; }
  int band_rows() const { return band_rows_; }
  int row_begin(int band) const { return band * band_rows_; }
  int row_end(int band) const;
  // Empties the bins, keeping their storage, and bins the next chunk of the scene's polygons
  // from index `first` on: at most chunk_entries copies (plus the bands of the polygon that
  // crossed the bound), in order; a polygon is never split between chunks. The chunk is cut
  // into `parts` consecutive shares binned in parallel. Returns the index of the first polygon
  // not taken: polygons.size() when all were. The same as plan(), fill_share() for each
  // share (on threads), then finish().
  std::size_t fill(const ScreenScene& scene, std::size_t first);
  // fill() in steps, for a caller that runs the shares on its own threads: plan() cuts the
  // chunk into planned_shares() shares, fill_share(p) bins share p (any order, concurrently),
  // finish() (after all shares) returns what fill() returns. plan() and finish() allocate
  // nothing.
  void plan(const ScreenScene& scene, std::size_t first) noexcept;
  int planned_shares() const { return planned_parts_; }
  void fill_share(int p);
  std::size_t finish() noexcept;
  // Band b's polygons of the current chunk in scene (id) order: part 0's, then part 1's, ...
  int parts() const { return used_parts_; }
  // Bytes the bins hold (their capacity, kept from chunk to chunk).
  std::size_t storage_bytes() const;
  const std::vector<BandPolygon>& band(int part, int b) const {
    return bins_[static_cast<std::size_t>(part)][static_cast<std::size_t>(b)];
  }

 private:
  // Bins scene polygons [first, last) into part p's bins until `budget` copies; returns where
  // it stopped (last when it took them all).
  std::size_t fill_part(int p, const ScreenScene& scene, std::size_t first, std::size_t last,
                        std::size_t budget);

  int height_ = 0;
  int band_rows_ = 1;
  int bands_ = 0;
  int used_parts_ = 0;
  std::size_t chunk_entries_ = kChunkEntries;
  double copies_per_polygon_ = 0.0;  // measured on the last chunk; sizes the next one
  std::vector<std::vector<std::vector<BandPolygon>>> bins_;  // [part][band]
  // The plan of the chunk being filled: shares [begin_, end_) and where each stopped.
  const ScreenScene* scene_ = nullptr;
  std::size_t first_ = 0, budget_ = 0;
  int planned_parts_ = 0;
  std::vector<std::size_t> begin_, end_, stopped_;
};

}  // namespace cgw
