#include "visibility/painter_order.h"

namespace cgw::painter {
namespace {

// How far `a`'s plane lies behind `b`'s at window point v (positive: a is farther).
double depth_gap(const ScreenPolygon& a, const ScreenPolygon& b, const FixedPoint& v) {
  const double x = to_pixels(v.x), y = to_pixels(v.y);
  return a.depth.at(x, y) - b.depth.at(x, y);
}

// Every sample of a piece of `poly` lies in the convex hull of its snapped vertices, and the
// gap between two planes is affine there, so a margin at every vertex holds at every sample.
bool vertices_behind(const ScreenPolygon& poly, const ScreenPolygon& plane, double margin) {
  for (const FixedPoint& v : poly.fixed) {
    if (!(depth_gap(poly, plane, v) > margin)) return false;
  }
  return true;
}

bool vertices_in_front(const ScreenPolygon& poly, const ScreenPolygon& plane, double margin) {
  for (const FixedPoint& v : poly.fixed) {
    if (!(depth_gap(plane, poly, v) > margin)) return false;
  }
  return true;
}

// (d): at every sample of the overlap, Q must be in front (the reference's comparison).
bool behind_wherever_projections_overlap(const ScreenScene& scene, const Piece& p, const Piece& q,
                                         SampleWalker& walker) {
  const ScreenPolygon& pp = scene.polygons[p.poly];
  const ScreenPolygon& qp = scene.polygons[q.poly];
  return walker.walk_shared(
      p, q, [&](int, int, const EyeRay& ray) { return painter::in_front_at(qp, pp, ray); });
}

}  // namespace

std::string_view to_string(Settled s) {
  switch (s) {
    case Settled::extents:
      return "extents";
    case Settled::p_behind_q_plane:
      return "p_behind_q_plane";
    case Settled::q_in_front_of_p_plane:
      return "q_in_front_of_p_plane";
    case Settled::projection:
      return "projection";
    case Settled::failed:
      return "failed";
  }
  return "failed";
}

Settled compare(const ScreenScene& scene, const Piece& p, const Piece& q, SampleWalker& walker) {
  if (intersect(p.box, q.box).empty()) return Settled::extents;
  // Pieces of one polygon tile it: their projections share no sample, which is (d) by
  // construction (and (b), (c) cannot tell a plane from itself).
  if (p.poly == q.poly) return Settled::projection;
  const ScreenPolygon& pp = scene.polygons[p.poly];
  const ScreenPolygon& qp = scene.polygons[q.poly];
  const double margin = p.tolerance + q.tolerance;
  if (vertices_behind(pp, qp, margin)) return Settled::p_behind_q_plane;
  if (vertices_in_front(qp, pp, margin)) return Settled::q_in_front_of_p_plane;
  if (behind_wherever_projections_overlap(scene, p, q, walker)) return Settled::projection;
  return Settled::failed;
}

}  // namespace cgw::painter
