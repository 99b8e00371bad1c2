#include "visibility/zbuffer_bins.h"

#include <algorithm>

#include "common/bands.h"

namespace cgw {
BandPolygon::BandPolygon(const ScreenPolygon& p)
    : id(p.id),
      row_begin(p.row_begin),
      row_end(p.row_end),
      edge_count(static_cast<std::uint32_t>(p.edges.size())),
      depth(p.depth) {
  if (p.edges.size() <= SmallPolygonSpanWalker::kMaxEdges) {
    // Slot by slot, not std::copy: a copy of a length known only at run time is a memmove call.
    for (std::size_t k = 0; k < SmallPolygonSpanWalker::kMaxEdges; ++k) {
      if (k < p.edges.size()) edges[k] = p.edges[k];
    }
  } else {
    many_edges = &p.edges;
  }
}

BandBins::BandBins(int height, int band_rows, int parts, std::size_t chunk_entries)
    : height_(std::max(height, 0)),
      band_rows_(std::max(band_rows, 1)),
      bands_((height_ + band_rows_ - 1) / band_rows_),
      bins_(static_cast<std::size_t>(std::max(parts, 1)),
            std::vector<std::vector<BandPolygon>>(static_cast<std::size_t>(bands_))),
      begin_(bins_.size()),
      end_(bins_.size()),
      stopped_(bins_.size()) {
  chunk_entries_ = std::max<std::size_t>(chunk_entries, 1);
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
  const std::size_t share = 2 * chunk_entries_ / bins_.size() / std::max<std::size_t>(bands_, 1);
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
    for (int b = lo; b < hi; ++b) bins[static_cast<std::size_t>(b)].emplace_back(poly);
    copies += static_cast<std::size_t>(std::max(hi - lo, 0));
  }
  return k;
}

void BandBins::plan(const ScreenScene& scene, std::size_t first) noexcept {
  scene_ = &scene;
  first_ = first;
  const std::size_t total = scene.polygons.size();
  const std::size_t parts = bins_.size();
  if (parts == 1 || total - first < 2 * parts) {  // one share: no estimate, no threads
    planned_parts_ = 1;
    budget_ = chunk_entries_;
    begin_[0] = first;
    end_[0] = total;
    return;
  }
  // Share sizes from the copies per polygon of the last chunk (the first chunk guesses one
  // band each). A share that reaches its budget early ends the chunk there: later shares are
  // dropped and binned again next time, so the order and the bound always hold.
  planned_parts_ = static_cast<int>(parts);
  budget_ = std::max<std::size_t>(chunk_entries_ / parts, 1);
  const double per_polygon = copies_per_polygon_ > 0 ? copies_per_polygon_ : 1.0;
  const std::size_t share =
      std::clamp<std::size_t>(static_cast<std::size_t>(static_cast<double>(budget_) / per_polygon),
                              1, (total - first + parts - 1) / parts);
  for (std::size_t p = 0; p < parts; ++p) {
    begin_[p] = std::min(first + p * share, total);
    end_[p] = std::min(begin_[p] + share, total);
  }
}

void BandBins::fill_share(int p) {
  const std::size_t q = static_cast<std::size_t>(p);
  stopped_[q] = fill_part(p, *scene_, begin_[q], end_[q], budget_);
}

std::size_t BandBins::finish() noexcept {
  used_parts_ = 0;
  std::size_t copies = 0;
  for (std::size_t p = 0; p < static_cast<std::size_t>(planned_parts_); ++p) {
    ++used_parts_;
    for (const std::vector<BandPolygon>& bin : bins_[p]) copies += bin.size();
    if (stopped_[p] < end_[p]) break;  // this share filled its budget: the chunk ends here
  }
  const std::size_t next = stopped_[static_cast<std::size_t>(used_parts_) - 1];
  if (planned_parts_ > 1) {
    copies_per_polygon_ =
        next > first_ ? static_cast<double>(copies) / static_cast<double>(next - first_) : 1.0;
  }
  return next;
}

std::size_t BandBins::fill(const ScreenScene& scene, std::size_t first) {
  plan(scene, first);
  run_on_threads(planned_shares(), [&](int p) { fill_share(p); });
  return finish();
}

}  // namespace cgw
