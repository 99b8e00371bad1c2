#include "visibility/painter_piece.h"

#include <cmath>
#include <limits>

namespace cgw::painter {
namespace {

// The size of the terms of z = dzdx x + dzdy y + z0 anywhere on the image (x, y within one
// pixel of it): the rounding of an evaluation, and of the plane itself, is relative to that.
double depth_tolerance(const DepthPlane& d, int width, int height) {
  const double terms =
      std::abs(d.dzdx) * (width + 1) + std::abs(d.dzdy) * (height + 1) + std::abs(d.z0) + 1.0;
  return kDepthTolerance * terms;
}

// Bounds, count and depth range of samples, gathered one at a time.
class Measure {
 public:
  void add(int i, int j, double z) {
    box_.col_begin = std::min(box_.col_begin, i);
    box_.col_end = std::max(box_.col_end, i + 1);
    box_.row_begin = std::min(box_.row_begin, j);
    box_.row_end = std::max(box_.row_end, j + 1);
    z_lo_ = std::min(z_lo_, z);
    z_hi_ = std::max(z_hi_, z);
    ++samples_;
  }
  void store_in(Piece& piece) const {
    piece.samples = samples_;
    if (samples_ == 0) {
      piece.box = {};
      piece.z_lo = piece.z_hi = 0.0;
      return;
    }
    piece.box = box_;
    piece.z_lo = z_lo_ - piece.tolerance;
    piece.z_hi = z_hi_ + piece.tolerance;
  }

 private:
  PixelBox box_{std::numeric_limits<int>::max(), std::numeric_limits<int>::min(),
                std::numeric_limits<int>::max(), std::numeric_limits<int>::min()};
  double z_lo_ = std::numeric_limits<double>::infinity();
  double z_hi_ = -std::numeric_limits<double>::infinity();
  std::uint64_t samples_ = 0;
};

bool cut_keeps(const ScreenScene& scene, const ScreenPolygon& self, const Cut& cut, int i, int j,
               const EyeRay& ray) {
  switch (cut.kind) {
    case Cut::Kind::plane:
      return in_front_at(scene.polygons[cut.other], self, ray) == cut.keep_first;
    case Cut::Kind::column:
      return (i < cut.at) == cut.keep_first;
    case Cut::Kind::row:
      return (j < cut.at) == cut.keep_first;
  }
  return false;
}

}  // namespace

PixelBox intersect(const PixelBox& a, const PixelBox& b) {
  return {std::max(a.col_begin, b.col_begin), std::min(a.col_end, b.col_end),
          std::max(a.row_begin, b.row_begin), std::min(a.row_end, b.row_end)};
}

bool SampleWalker::passes_cuts(const Piece& piece, int i, int j, const EyeRay& ray) const {
  const ScreenPolygon& self = scene_.polygons[piece.poly];
  for (const Cut& cut : piece.cuts) {
    if (!cut_keeps(scene_, self, cut, i, j, ray)) return false;
  }
  return true;
}

Piece whole_polygon(const ScreenScene& scene, std::size_t poly, SampleWalker& walker) {
  const ScreenPolygon& sp = scene.polygons[poly];
  Piece piece;
  piece.poly = poly;
  piece.tolerance = depth_tolerance(sp.depth, scene.width(), scene.height());
  piece.box = {sp.col_begin, sp.col_end, sp.row_begin, sp.row_end};  // conservative, to walk
  Measure m;
  walker.walk<false>(piece, piece.box, [&](int i, int j, const EyeRay&) {
    m.add(i, j, sp.depth.at_pixel_centre(i, j));
    return true;
  });
  m.store_in(piece);
  return piece;
}

std::optional<std::pair<Piece, Piece>> split(const ScreenScene& scene, const Piece& piece,
                                             const Cut& cut, SampleWalker& walker) {
  const ScreenPolygon& sp = scene.polygons[piece.poly];
  Measure first, second;
  walker.walk(piece, piece.box, [&](int i, int j, const EyeRay& ray) {
    const double z = sp.depth.at_pixel_centre(i, j);
    (cut_keeps(scene, sp, cut, i, j, ray) ? first : second).add(i, j, z);
    return true;
  });
  std::pair<Piece, Piece> out{piece, piece};
  out.first.cuts.push_back(cut);
  out.second.cuts.push_back(cut.complement());
  first.store_in(out.first);
  second.store_in(out.second);
  if (out.first.samples == 0 || out.second.samples == 0) return std::nullopt;
  return out;
}

}  // namespace cgw::painter
