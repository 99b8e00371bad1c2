// Embree 3 (Intel's ray tracing kernels, Debian's libembree-dev) as a peer for the ray-casting
// bench only: the same triangles and the same primary rays as raycast-kdtree, timed in the same
// run, and its hits compared with ours pixel by pixel. Built only when CMake finds Embree.
#pragma once

#include <optional>
#include <vector>

#include "scene/scene.h"

namespace cgw::peers {

struct EmbreeCast {
  double build_ms = 0.0;       // rtcCommitScene (BVH build)
  double trace_ms = 0.0;       // one rtcIntersect1 per pixel centre
  std::vector<PolygonId> ids;  // row-major, like VisibilityFrame::ids
};

bool embree_available();

// Casts the eye ray through every pixel centre of a width x height image, with `threads`
// threads tracing horizontal bands. Rays run from the near to the far plane, as the view volume
// clips. Geometry is moved by -eye before it is rounded to float (Embree's precision).
// nullopt when Embree was not found at build time.
std::optional<EmbreeCast> embree_cast(const Scene& scene, int width, int height, int threads);

}  // namespace cgw::peers
