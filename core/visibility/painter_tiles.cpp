#include "visibility/painter_tiles.h"

#include <algorithm>

namespace cgw::painter {

PieceTiles::PieceTiles(int width, int height)
    : columns_(std::max(1, (width + kTileSide - 1) / kTileSide)),
      rows_(std::max(1, (height + kTileSide - 1) / kTileSide)),
      tiles_(static_cast<std::size_t>(columns_) * static_cast<std::size_t>(rows_)) {}

void PieceTiles::grow_stamps(std::size_t piece) {
  if (piece >= seen_.size()) seen_.resize(std::max(piece + 1, 2 * seen_.size()), 0);
}

std::size_t PieceTiles::entries_near(const PixelBox& box) const {
  if (box.empty()) return 0;
  std::size_t n = 0;
  const int c1 = tile_of_column(box.col_end - 1), r1 = tile_of_row(box.row_end - 1);
  for (int r = tile_of_row(box.row_begin); r <= r1; ++r) {
    for (int c = tile_of_column(box.col_begin); c <= c1; ++c)
      n += tiles_[static_cast<std::size_t>(r * columns_ + c)].size();
  }
  return n;
}

void PieceTiles::add(std::size_t piece, const PixelBox& box) {
  grow_stamps(piece);
  if (box.empty()) return;
  const int c1 = tile_of_column(box.col_end - 1), r1 = tile_of_row(box.row_end - 1);
  for (int r = tile_of_row(box.row_begin); r <= r1; ++r) {
    for (int c = tile_of_column(box.col_begin); c <= c1; ++c) {
      tiles_[static_cast<std::size_t>(r * columns_ + c)].push_back(piece);
    }
  }
}

}  // namespace cgw::painter
