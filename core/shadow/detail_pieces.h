// The notes' shadow detail polygons proper: a receiver P, in its plane (2D), cut by the shadow
// polygons cast onto it into convex pieces, each wholly lit or wholly in one shadow. P is first
// triangulated; each shadow polygon (triangulated too) is subtracted from every piece by
// clipping against its edges one at a time: the part outside an edge is a new piece, the part
// inside goes on to the next edge, and what is inside all three is in that shadow. The lit
// pieces are the parts of P the light reaches, attached to P as surface detail.
#pragma once

#include <cstdint>
#include <glm/glm.hpp>
#include <vector>

#include "visibility/frame.h"

namespace cgw {

struct DetailPiece {
  std::vector<glm::dvec2> outline;           // convex, counter-clockwise
  PolygonId shadowed_by = kBackgroundId;     // background: lit
  glm::dvec2 lo{0.0}, hi{0.0};               // bounding box
  bool contains(const glm::dvec2& p) const;  // edges included
};

// P's outline (2D, any winding, simple) cut by the shadows (each a simple 2D outline with the
// polygon that casts it). Throws AlgorithmError once more than `max_pieces` would be made.
std::vector<DetailPiece> split_into_detail_pieces(
    const std::vector<glm::dvec2>& receiver,
    const std::vector<std::pair<PolygonId, std::vector<glm::dvec2>>>& shadows,
    std::size_t max_pieces);

double area_of(const std::vector<glm::dvec2>& outline);  // signed: positive counter-clockwise

}  // namespace cgw
