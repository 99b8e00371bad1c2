#include "visibility/painter_piece.h"

#include <algorithm>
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

CutLine cut_line(const ScreenScene& scene, const Piece& piece, const Cut& cut) {
  CutLine line;
  switch (cut.kind) {
    case Cut::Kind::plane: {
      const DepthPlane& self = scene.polygons[piece.poly].depth;
      const DepthPlane& other = scene.polygons[cut.other].depth;
      line = {other.dzdx - self.dzdx, other.dzdy - self.dzdy, other.z0 - self.z0};
      break;
    }
    case Cut::Kind::column:
      line = {1.0, 0.0, -static_cast<double>(cut.at)};
      break;
    case Cut::Kind::row:
      line = {0.0, 1.0, -static_cast<double>(cut.at)};
      break;
  }
  if (!cut.keep_first) line = {-line.a, -line.b, -line.c};
  return line;
}

namespace {

double side(const CutLine& line, const glm::dvec2& p) {
  return line.a * p.x + line.b * p.y + line.c;
}

// Sutherland and Hodgman's clip of a polygon by one half-plane (side < 0 kept).
std::vector<glm::dvec2> clip(const std::vector<glm::dvec2>& polygon, const CutLine& line) {
  std::vector<glm::dvec2> out;
  for (std::size_t k = 0; k < polygon.size(); ++k) {
    const glm::dvec2& a = polygon[k];
    const glm::dvec2& b = polygon[(k + 1) % polygon.size()];
    const double sa = side(line, a), sb = side(line, b);
    if (sa < 0.0) out.push_back(a);
    if ((sa < 0.0) != (sb < 0.0)) out.push_back(a + (b - a) * (sa / (sa - sb)));
  }
  return out;
}

}  // namespace

std::vector<glm::dvec2> piece_outline(const ScreenScene& scene, const Piece& piece) {
  std::vector<glm::dvec2> outline;
  for (const glm::dvec3& v : scene.polygons[piece.poly].window) outline.emplace_back(v.x, v.y);
  for (const Cut& cut : piece.cuts) outline = clip(outline, cut_line(scene, piece, cut));
  return outline;
}

std::vector<glm::dvec2> chord(const std::vector<glm::dvec2>& outline, const CutLine& line) {
  const glm::dvec2 along(-line.b, line.a);
  std::vector<glm::dvec2> crossings;
  for (std::size_t k = 0; k < outline.size(); ++k) {
    const glm::dvec2& a = outline[k];
    const glm::dvec2& b = outline[(k + 1) % outline.size()];
    const double sa = side(line, a), sb = side(line, b);
    if ((sa < 0.0) != (sb < 0.0)) crossings.push_back(a + (b - a) * (sa / (sa - sb)));
  }
  if (crossings.size() < 2) return {};
  const auto by_position = [&](const glm::dvec2& p, const glm::dvec2& q) {
    return glm::dot(p, along) < glm::dot(q, along);
  };
  return {*std::min_element(crossings.begin(), crossings.end(), by_position),
          *std::max_element(crossings.begin(), crossings.end(), by_position)};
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
