// Which of the painter's pieces may overlap P on screen: test (a) for the whole list at once.
// The window is cut into square tiles; a piece is listed in every tile its pixel box touches.
// Two pieces that share no tile have disjoint boxes, so test (a) settles them without being
// run, and the depth sort only looks at the pieces near P instead of walking all of L for every
// head it tries (which made it quadratic in the pieces times the attempts). Pieces leave the
// index lazily: a tile drops entries that are no longer in the list when it is next read.
#pragma once

#include <cstddef>
#include <cstdint>
#include <vector>

#include "visibility/painter_piece.h"

namespace cgw::painter {

class PieceTiles {
 public:
  static constexpr int kTileSide = 16;  // pixels

  PieceTiles(int width, int height);
  void add(std::size_t piece, const PixelBox& box);
  // Appends to `out` every piece in the tiles `box` touches for which alive(piece) holds, each
  // once; the others are dropped from the tiles for good (alive must mean "still in the list",
  // nothing narrower). Order is not kept: the caller puts what it keeps in order.
  template <typename Alive>
  void near(const PixelBox& box, Alive&& alive, std::vector<std::size_t>& out);
  // What near() would read: the entries of the tiles `box` touches (dead ones included).
  std::size_t entries_near(const PixelBox& box) const;

 private:
  int tile_of_column(int i) const { return i / kTileSide; }
  int tile_of_row(int j) const { return j / kTileSide; }
  void grow_stamps(std::size_t piece);

  int columns_ = 0, rows_ = 0;
  std::vector<std::vector<std::size_t>> tiles_;  // row-major
  std::vector<std::uint32_t> seen_;              // by piece: the query that last listed it
  std::uint32_t query_ = 0;
};

template <typename Alive>
void PieceTiles::near(const PixelBox& box, Alive&& alive, std::vector<std::size_t>& out) {
  if (box.empty()) return;
  ++query_;
  const int c1 = tile_of_column(box.col_end - 1), r1 = tile_of_row(box.row_end - 1);
  for (int r = tile_of_row(box.row_begin); r <= r1; ++r) {
    for (int c = tile_of_column(box.col_begin); c <= c1; ++c) {
      std::vector<std::size_t>& tile = tiles_[static_cast<std::size_t>(r * columns_ + c)];
      std::size_t kept = 0;
      for (const std::size_t piece : tile) {
        if (!alive(piece)) continue;  // drawn or split: gone for good
        tile[kept++] = piece;
        if (seen_[piece] != query_) {
          seen_[piece] = query_;
          out.push_back(piece);
        }
      }
      tile.resize(kept);
    }
  }
}

}  // namespace cgw::painter
