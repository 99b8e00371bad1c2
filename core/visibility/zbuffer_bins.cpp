#include "visibility/zbuffer_bins.h"

#include <algorithm>

#include "common/bands.h"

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

BandBins::BandBins(int height, int band_rows, int parts)
    : height_(std::max(height, 0)),
      band_rows_(std::max(band_rows, 1)),
      bands_((height_ + band_rows_ - 1) / band_rows_),
      bins_(static_cast<std::size_t>(std::max(parts, 1)),
            std::vector<std::vector<BandPolygon>>(static_cast<std::size_t>(bands_))) {
}

std::size_t BandBins::storage_bytes() const {
  std::size_t bytes = 0;
  for (const auto& part : bins_) {
    for (const std::vector<BandPolygon>& bin : part) bytes += bin.capacity() * sizeof(BandPolygon);
  }
  return bytes;
}

int BandBins::row_end(int band) const { return std::min(row_begin(band) + band_rows_, height_); }

std::size_t BandBins::fill_part(int p, const ScreenScene& scene, std::size_t first,
                                std::size_t last, std::size_t budget) {
  std::vector<std::vector<BandPolygon>>& bins = bins_[static_cast<std::size_t>(p)];
  // Room for twice a band's even share of a chunk, or for every polygon of the share when there
  // are fewer (a bin holds each at most once): few bins grow, and a small scene reserves little.
  const std::size_t share = 2 * kChunkEntries / bins_.size() / std::max<std::size_t>(bands_, 1);
  for (std::vector<BandPolygon>& bin : bins) {
    bin.clear();
    bin.reserve(std::min(share, last - first));
  }
  std::size_t copies = 0;
  std::size_t k = first;
  for (; k < last && copies < budget; ++k) {
    const ScreenPolygon& poly = scene.polygons[k];
    if (poly.row_end <= poly.row_begin) continue;
    const int lo = poly.row_begin / band_rows_;
    const int hi = std::min((poly.row_end - 1) / band_rows_ + 1, bands_);
    const BandPolygon copy = copy_for_band(poly);
    for (int b = lo; b < hi; ++b) bins[static_cast<std::size_t>(b)].push_back(copy);
    copies += static_cast<std::size_t>(std::max(hi - lo, 0));
  }
  return k;
}

std::size_t BandBins::fill(const ScreenScene& scene, std::size_t first) {
  const std::size_t total = scene.polygons.size();
  const std::size_t parts = bins_.size();
  const std::size_t budget = kChunkEntries / parts;  // per part
  if (parts == 1 || total - first < 2 * parts) {  // one share: no estimate, no threads
    used_parts_ = 1;
    return fill_part(0, scene, first, total, kChunkEntries);
  }
  // Share sizes from the copies per polygon of the last chunk (the first chunk guesses one
  // band each). A share that reaches its budget early ends the chunk there: later shares are
  // dropped and binned again next time, so the order and the bound always hold.
  const double per_polygon = copies_per_polygon_ > 0 ? copies_per_polygon_ : 1.0;
  const std::size_t share = std::clamp<std::size_t>(
      static_cast<std::size_t>(static_cast<double>(budget) / per_polygon), 1,
      (total - first + parts - 1) / parts);
  std::vector<std::size_t> begin(parts), end(parts), stopped(parts);
  for (std::size_t p = 0; p < parts; ++p) {
    begin[p] = std::min(first + p * share, total);
    end[p] = std::min(begin[p] + share, total);
  }
  run_on_threads(static_cast<int>(parts), [&](int p) {
    const std::size_t q = static_cast<std::size_t>(p);
    stopped[q] = fill_part(p, scene, begin[q], end[q], budget);
  });
  used_parts_ = 0;
  std::size_t copies = 0;
  for (std::size_t p = 0; p < parts; ++p) {
    ++used_parts_;
    for (const std::vector<BandPolygon>& bin : bins_[p]) copies += bin.size();
    if (stopped[p] < end[p]) break;  // this share filled its budget: the chunk ends here
  }
  const std::size_t next = stopped[static_cast<std::size_t>(used_parts_) - 1];
  copies_per_polygon_ = next > first ? static_cast<double>(copies) / static_cast<double>(next - first) : 1.0;
  return next;
}

}  // namespace cgw
