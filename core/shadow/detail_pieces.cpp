#include "shadow/detail_pieces.h"

#include <algorithm>
#include <limits>
#include <string>

#include "common/options.h"
#include "geometry/polygon_area.h"
#include "geometry/triangulate.h"
#include "visibility/visibility_algorithm.h"

namespace cgw {
namespace {

using Outline = std::vector<glm::dvec2>;

double cross(const glm::dvec2& a, const glm::dvec2& b, const glm::dvec2& p) {
  return (b.x - a.x) * (p.y - a.y) - (b.y - a.y) * (p.x - a.x);
}

// The part of a convex outline on the left of a -> b (side = +1) or on its right (side = -1).
Outline clip_half_plane(const Outline& in, const glm::dvec2& a, const glm::dvec2& b, double side) {
  Outline out;
  const std::size_t n = in.size();
  for (std::size_t i = 0; i < n; ++i) {
    const glm::dvec2& p = in[i];
    const glm::dvec2& q = in[(i + 1) % n];
    const double dp = side * cross(a, b, p), dq = side * cross(a, b, q);
    if (dp >= 0) out.push_back(p);
    if ((dp > 0 && dq < 0) || (dp < 0 && dq > 0)) out.push_back(p + (q - p) * (dp / (dp - dq)));
  }
  return out;
}

// Triangles of a simple outline, each counter-clockwise.
std::vector<Outline> triangles_of(const Outline& outline) {
  std::vector<glm::dvec3> lifted;
  for (const glm::dvec2& p : outline) lifted.emplace_back(p, 0.0);
  std::vector<Outline> out;
  for (const Triangle& t : triangulate_polygon(lifted)) {
    Outline tri = {outline[t[0]], outline[t[1]], outline[t[2]]};
    if (area_of(tri) < 0) std::swap(tri[1], tri[2]);
    out.push_back(std::move(tri));
  }
  return out;
}

DetailPiece piece_of(Outline outline, PolygonId shadowed_by) {
  DetailPiece piece{std::move(outline), shadowed_by, glm::dvec2(0.0), glm::dvec2(0.0)};
  piece.lo = glm::dvec2(std::numeric_limits<double>::infinity());
  piece.hi = -piece.lo;
  for (const glm::dvec2& p : piece.outline) {
    piece.lo = glm::min(piece.lo, p);
    piece.hi = glm::max(piece.hi, p);
  }
  return piece;
}

}  // namespace

double area_of(const Outline& outline) { return twice_signed_area(outline) / 2.0; }

bool DetailPiece::contains(const glm::dvec2& p) const {
  if (p.x < lo.x || p.x > hi.x || p.y < lo.y || p.y > hi.y) return false;
  for (std::size_t i = 0, n = outline.size(); i < n; ++i) {
    if (cross(outline[i], outline[(i + 1) % n], p) < 0) return false;
  }
  return true;
}

std::vector<DetailPiece> split_into_detail_pieces(
    const Outline& receiver, const std::vector<std::pair<PolygonId, Outline>>& shadows,
    std::size_t max_pieces) {
  // A piece thinner than this (relative to P's area) is a rounding sliver, not a piece.
  const double sliver = 1e-12 * std::max(std::abs(area_of(receiver)), 1e-300);
  std::vector<DetailPiece> pieces;
  for (Outline& t : triangles_of(receiver)) pieces.push_back(piece_of(std::move(t), kBackgroundId));
  for (const auto& [caster, outline] : shadows) {
    for (const Outline& shadow : triangles_of(outline)) {
      std::vector<DetailPiece> next;
      for (DetailPiece& piece : pieces) {
        const bool apart = piece.shadowed_by != kBackgroundId;  // shadowed already: stays so
        Outline rest = piece.outline;
        for (std::size_t e = 0; e < 3 && !apart && rest.size() >= 3; ++e) {
          const glm::dvec2& a = shadow[e];
          const glm::dvec2& b = shadow[(e + 1) % 3];
          Outline outside = clip_half_plane(rest, a, b, -1.0);
          if (outside.size() >= 3 && area_of(outside) > sliver) {
            next.push_back(piece_of(std::move(outside), kBackgroundId));
          }
          rest = clip_half_plane(rest, a, b, 1.0);
        }
        if (apart) {
          next.push_back(std::move(piece));
        } else if (rest.size() >= 3 && area_of(rest) > sliver) {
          next.push_back(piece_of(std::move(rest), caster));
        }
        if (next.size() > max_pieces) {
          throw AlgorithmError("shadow-polygons: one receiver needs more than " +
                               std::to_string(max_pieces) + " detail pieces (max-pieces)");
        }
      }
      pieces = std::move(next);
    }
  }
  return pieces;
}

}  // namespace cgw
