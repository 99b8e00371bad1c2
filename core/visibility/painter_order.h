// The painter's four ordering tests of P against Q (course notes, step 4), cheapest first. Each
// is a sufficient condition for "drawing P before Q is right": at no sample that both cover is
// P in front of Q. The first three are conservative (a test that is not sure fails); the
// fourth decides sample by sample with the reference's depth comparison, so it is exact.
#pragma once

#include <string_view>

#include "visibility/painter_piece.h"

namespace cgw::painter {

enum class Settled {
  extents,                // (a) the screen bounding boxes do not overlap
  p_behind_q_plane,       // (b) P lies wholly behind Q's plane
  q_in_front_of_p_plane,  // (c) Q lies wholly in front of P's plane
  projection,             // (d) where the projections overlap, P is behind Q at every sample
  failed,                 // P is in front of Q somewhere: Q must be drawn first
};
std::string_view to_string(Settled s);

// False when Q's depth range lies wholly in front of P's: then P may be drawn first without
// any test (the pre-test of step 3, z_max(Q) > z_min(P)).
inline bool depth_ranges_overlap(const Piece& p, const Piece& q) { return !(q.z_hi < p.z_lo); }

// Runs tests (a) to (d) in order and says which settled the pair, or `failed`.
Settled compare(const ScreenScene& scene, const Piece& p, const Piece& q, SampleWalker& walker);

}  // namespace cgw::painter
