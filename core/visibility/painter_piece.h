// The painter's list entries: a polygon, or a piece of one left by splitting.
//
// A piece is its parent ScreenPolygon (same id, same raster edges, so its coverage is exactly
// the parent's) plus cuts. A plane cut keeps the samples where the other polygon's plane is
// nearer (or, for the other piece, not nearer), decided per pixel centre by the same
// double-precision comparison, ties to the lower id, that the reference (raycast) makes. The
// two pieces of a split therefore tile their parent sample for sample, and every piece of a
// polygon is a set of the parent's samples: no precision is lost by splitting, however often.
#pragma once

#include <algorithm>
#include <cstddef>
#include <cstdint>
#include <optional>
#include <utility>
#include <vector>

#include "pipeline/ray_depth.h"
#include "pipeline/screen_scene.h"

namespace cgw::painter {

// Relative tolerance of the window-depth tests (depth range, plane sides): a test decided by
// less than this fraction of the size of the depth-plane terms counts as "not sure" and fails,
// which is always safe (it leads to the exact per-sample test, a swap or a split).
inline constexpr double kDepthTolerance = 1e-9;

// Is `a` seen in front of `b` along the ray? The reference's own rule (pipeline/ray_depth.h),
// so the two make bit-identical depth decisions.
inline bool in_front_at(const ScreenPolygon& a, const ScreenPolygon& b, const EyeRay& ray) {
  return ray_depth_wins(a, b, ray);
}

// Pixels [col_begin, col_end) x [row_begin, row_end).
struct PixelBox {
  int col_begin = 0, col_end = 0, row_begin = 0, row_end = 0;
  bool empty() const { return col_begin >= col_end || row_begin >= row_end; }
  int columns() const { return col_end - col_begin; }
  int rows() const { return row_end - row_begin; }
};
PixelBox intersect(const PixelBox& a, const PixelBox& b);

// One cut that a split added to a piece.
struct Cut {
  enum class Kind {
    plane,   // keep samples where `other`'s plane is in front of the piece == keep_first
    column,  // keep columns i < at == keep_first (fallback split, see painter.cpp step 3)
    row,     // keep rows j < at == keep_first
  };
  Kind kind = Kind::plane;
  std::size_t other = 0;  // plane: index of the other polygon in ScreenScene::polygons
  int at = 0;             // column, row: where the cut is
  bool keep_first = true;
  Cut complement() const {
    Cut c = *this;
    c.keep_first = !keep_first;
    return c;
  }
};

struct Piece {
  std::size_t poly = 0;  // index into ScreenScene::polygons
  int number = 0;        // 0: the whole polygon; pieces of a split get the next free numbers
  std::vector<Cut> cuts;
  // Measured over the piece's samples: exact pixel bounds and count; window-depth range
  // widened by the tolerance, so "Q's range lies wholly before P's" is a safe conclusion.
  PixelBox box;
  std::uint64_t samples = 0;
  double z_lo = 0.0, z_hi = 0.0;
  double tolerance = 0.0;  // absolute window-depth tolerance of this polygon's plane
};

// Walks a piece's samples inside `within`, row by row, left to right, giving each with its eye
// ray. The visitor returns false to stop; walk() then returns false. kWithRay = false skips
// making rays the visitor does not read (the ray passed is then only valid for pieces with a
// plane cut). One walk at a time per walker: it reuses its span buffers.
class SampleWalker {
 public:
  explicit SampleWalker(const ScreenScene& scene) : scene_(scene) {}
  template <bool kWithRay = true, typename Visit>
  bool walk(const Piece& piece, const PixelBox& within, Visit&& visit);
  // The same for the samples that both pieces hold (the overlap of their projections), row by
  // row as the intersection of their covered spans.
  template <typename Visit>
  bool walk_shared(const Piece& a, const Piece& b, Visit&& visit);
  bool passes_cuts(const Piece& piece, int i, int j, const EyeRay& ray) const;

 private:
  const ScreenScene& scene_;
  std::vector<PixelSpan> spans_, other_spans_;
  std::vector<std::int64_t> scratch_;
};

// Where a cut divides the window plane, for drawing: the piece keeps the side where
// a x + b y + c < 0 (window pixels). A plane cut's line is where the two polygons' window-depth
// planes meet (z_other - z_self = 0: the other is nearer on the kept side when keep_first), which
// is where their eye-space planes cross, seen from the eye; a column or row cut's is x = at or
// y = at, between the samples it separates.
struct CutLine {
  double a = 0.0, b = 0.0, c = 0.0;
};
CutLine cut_line(const ScreenScene& scene, const Piece& piece, const Cut& cut);

// The piece's outline in window pixels: its polygon's clipped window vertices cut by the line of
// each of its cuts (empty when nothing is left). The samples are the piece; this is the region
// they tile, for drawing.
std::vector<glm::dvec2> piece_outline(const ScreenScene& scene, const Piece& piece);

// The part of `line` inside `outline` (its first and last crossing of the outline's edges, so
// the whole chord for a convex outline); empty when the line misses it.
std::vector<glm::dvec2> chord(const std::vector<glm::dvec2>& outline, const CutLine& line);

// The whole polygon as the first piece, measured.
Piece whole_polygon(const ScreenScene& scene, std::size_t poly, SampleWalker& walker);

// Splits `piece` by `cut` into (kept by cut, kept by its complement), both measured; nothing
// when one of them would be empty (the split would not make progress).
std::optional<std::pair<Piece, Piece>> split(const ScreenScene& scene, const Piece& piece,
                                             const Cut& cut, SampleWalker& walker);

// --- template definition ---

inline bool has_plane_cut(const Piece& piece) {
  return std::any_of(piece.cuts.begin(), piece.cuts.end(),
                     [](const Cut& c) { return c.kind == Cut::Kind::plane; });
}

template <bool kWithRay, typename Visit>
bool SampleWalker::walk(const Piece& piece, const PixelBox& within, Visit&& visit) {
  const PixelBox box = intersect(piece.box, within);
  const ScreenPolygon& poly = scene_.polygons[piece.poly];
  const bool has_cuts = !piece.cuts.empty();
  const bool make_rays = kWithRay || has_plane_cut(piece);
  EyeRay ray{};
  for (int j = box.row_begin; j < box.row_end; ++j) {
    spans_.clear();
    covered_spans(poly.edges, j, scene_.width(), spans_, scratch_);
    for (const PixelSpan& span : spans_) {
      const int begin = std::max(span.begin, box.col_begin);
      const int end = std::min(span.end, box.col_end);
      for (int i = begin; i < end; ++i) {
        if (make_rays) ray = sample_ray(scene_.view, i, j);
        if (has_cuts && !passes_cuts(piece, i, j, ray)) continue;
        if (!visit(i, j, ray)) return false;
      }
    }
  }
  return true;
}

template <typename Visit>
bool SampleWalker::walk_shared(const Piece& a, const Piece& b, Visit&& visit) {
  const PixelBox box = intersect(a.box, b.box);
  const ScreenPolygon& pa = scene_.polygons[a.poly];
  const ScreenPolygon& pb = scene_.polygons[b.poly];
  for (int j = box.row_begin; j < box.row_end; ++j) {
    spans_.clear();
    covered_spans(pa.edges, j, scene_.width(), spans_, scratch_);
    if (spans_.empty()) continue;
    other_spans_.clear();
    covered_spans(pb.edges, j, scene_.width(), other_spans_, scratch_);
    // Both lists are sorted and disjoint: merge them.
    std::size_t u = 0, v = 0;
    while (u < spans_.size() && v < other_spans_.size()) {
      const int begin = std::max({spans_[u].begin, other_spans_[v].begin, box.col_begin});
      const int end = std::min({spans_[u].end, other_spans_[v].end, box.col_end});
      for (int i = begin; i < end; ++i) {
        const EyeRay ray = sample_ray(scene_.view, i, j);
        if (!passes_cuts(a, i, j, ray) || !passes_cuts(b, i, j, ray)) continue;
        if (!visit(i, j, ray)) return false;
      }
      if (spans_[u].end < other_spans_[v].end) {
        ++u;
      } else {
        ++v;
      }
    }
  }
  return true;
}

}  // namespace cgw::painter
