// Ray casting with a kd-tree, in window space. After the perspective divide the view volume is
// the canonical box and projection is parallel (the course: "turn perspective into parallel
// projection"): the ray through a pixel centre is the line x = i + 0.5, y = j + 0.5 running
// along window depth z. The tree is built over each polygon's box in (x, y, z_w); a ray visits
// the leaves along its line front to back and stops when its nearest hit lies before the next
// leaf. Each candidate is decided by the reference's own rule (covers_sample, then ray_depth
// with lower-id ties), so the id buffer is exactly raycast's.
//
// Used by the `raycast-kdtree` visibility algorithm, by picking (`workbench pick`, the GUI),
// and by the from-point PVS.
#pragma once

#include <cstdint>
#include <vector>

#include "accel/kdtree.h"
#include "pipeline/screen_scene.h"

namespace cgw {

struct ScreenHit {
  PolygonId id = kBackgroundId;
  std::size_t polygon = 0;  // index into ScreenScene::polygons when id != background
  double eye_depth = 0.0;   // ray parameter: eye-space depth (ray_depth)
  std::uint32_t hits = 0;   // candidates whose area contains the sample
};

struct RayWork {
  std::uint32_t nodes_visited = 0;
  std::uint32_t primitives_tested = 0;
};

// Each polygon's box in window space, wide enough that every sample it covers lies inside it:
// x, y from its snapped vertices (exact); z from its window depths, widened by how far its
// depth plane moves across the snapping (half a grid step in x and in y) for a margin.
Aabb window_box(const ScreenPolygon& polygon);

class ScreenRayCaster {
 public:
  ScreenRayCaster(const ScreenScene& scene, const KdTreeOptions& options = {});

  // The polygon seen at pixel (i, j)'s centre. `mailbox` is per-thread scratch (one slot per
  // polygon) so that a polygon referenced by several leaves is tested once per ray; `ray` must
  // grow by one for every call that uses the same mailbox.
  ScreenHit cast(int i, int j, std::vector<std::uint32_t>& mailbox, std::uint32_t ray,
                 RayWork& work) const;
  // The same, with its own scratch: for one-off queries (picking).
  ScreenHit cast(int i, int j, RayWork& work) const;

  const KdTree& tree() const { return tree_; }
  const ScreenScene& scene() const { return scene_; }

 private:
  const ScreenScene& scene_;
  KdTree tree_;
};

// What is under a pixel, in world terms, for `workbench pick` and the GUI.
struct PickResult {
  ScreenHit hit;
  glm::dvec3 world_point{0.0};  // where the pixel centre's ray meets the polygon
  double distance = 0.0;        // from the eye to world_point
  RayWork work;
};
PickResult pick(const ScreenRayCaster& caster, int i, int j);

}  // namespace cgw
