#include "visibility/zbuffer_bins.h"

#include <algorithm>

namespace cgw {
namespace {

BandPolygon copy_for_band(const ScreenPolygon& p) {
  BandPolygon out;
  out.id = p.id;
  out.row_begin = p.row_begin;
  out.row_end = p.row_end;
  out.edge_count = static_cast<std::uint32_t>(p.edges.size());
  out.depth = p.depth;
  if (p.edges.size() <= SmallPolygonSpanWalker::kMaxEdges) {
    std::copy(p.edges.begin(), p.edges.end(), out.edges);
  } else {
    out.many_edges = &p.edges;
  }
  return out;
}

}  // namespace

BandBins::BandBins(int height, int band_rows)
    : height_(std::max(height, 0)),
      band_rows_(std::max(band_rows, 1)),
      bands_((height_ + band_rows_ - 1) / band_rows_),
      bins_(static_cast<std::size_t>(bands_)) {
  // Room for twice a band's even share of a chunk: few bins grow, and pages left untouched are
  // never faulted in.
  for (std::vector<BandPolygon>& bin : bins_) bin.reserve(2 * kChunkEntries / bins_.size());
}

int BandBins::row_end(int band) const { return std::min(row_begin(band) + band_rows_, height_); }

std::size_t BandBins::fill(const ScreenScene& scene, std::size_t first) {
  for (std::vector<BandPolygon>& bin : bins_) bin.clear();
  std::size_t entries = 0;
  std::size_t k = first;
  for (; k < scene.polygons.size() && entries < kChunkEntries; ++k) {
    const ScreenPolygon& p = scene.polygons[k];
    if (p.row_end <= p.row_begin) continue;
    const int lo = p.row_begin / band_rows_;
    const int hi = std::min((p.row_end - 1) / band_rows_ + 1, bands_);
    const BandPolygon copy = copy_for_band(p);
    for (int b = lo; b < hi; ++b) bins_[static_cast<std::size_t>(b)].push_back(copy);
    entries += static_cast<std::size_t>(std::max(hi - lo, 0));
  }
  return k;
}

}  // namespace cgw
