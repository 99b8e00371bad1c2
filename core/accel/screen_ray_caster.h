// Ray casting with a kd-tree, in window space. After the perspective divide the view volume is
// the canonical box and projection is parallel (the course: "turn perspective into parallel
// projection"): the ray through a pixel centre is the line x = i + 0.5, y = j + 0.5 running
// along window depth z. Each candidate is decided by the reference's own rule (covers_sample,
// then ray_depth with lower-id ties), so the id buffer is exactly raycast's.
//
//  1. Bounds: each polygon's box in (x, y, z_w): by default the box of the pixel centres it
//     covers (accel/sample_clipper.h), or of its snapped vertices (`clip=boxes`).
//  2. Tree: split by the projected-area heuristic (every ray runs along z, so the chance that
//     a ray meets a cell is its area on the screen), planes between rows and columns of rays;
//     a polygon straddling a plane is clipped to each side at its samples (perfect splits).
//  3. Leaves: each reference as 16 bytes in leaf order, nearest first: its pixel-centre box,
//     its nearest depth in the leaf, and whether it covers every pixel centre of its box.
//  4. Walk: the ray visits the leaves along its line front to back and, in each, the
//     references nearest first; it leaves a leaf once its nearest hit lies before the next
//     reference, and the tree once it lies before the next leaf (each by more than rounding).
//
// Used by the `raycast-kdtree` visibility algorithm, by picking (`workbench pick`, the GUI),
// and by the from-point PVS.
#pragma once

#include <cstdint>
#include <optional>
#include <string_view>
#include <vector>

#include "accel/kdtree.h"
#include "pipeline/screen_scene.h"

namespace cgw {

class SampleClipper;

// The chance model of the split search: projected area (rays all along z) or surface area.
enum class KdCost { projected_area, surface_area };
std::string_view to_string(KdCost cost);
std::optional<KdCost> parse_kd_cost(std::string_view name);

// Where a polygon lies inside a cell: at its covered pixel centres, or its snapped box.
enum class KdClip { samples, boxes };
std::string_view to_string(KdClip clip);
std::optional<KdClip> parse_kd_clip(std::string_view name);

struct ScreenTreeOptions {
  KdTreeOptions tree;  // split rule, height bound, leaf size, build threads
  KdCost cost = KdCost::projected_area;
  KdClip clip = KdClip::samples;
};

// Images up to this many pixels a side (leaf references store pixel bounds in 16 bits).
inline constexpr int kMaxRayCasterSide = 65535;

struct ScreenHit {
  PolygonId id = kBackgroundId;
  std::size_t polygon = 0;  // index into ScreenScene::polygons when id != background
  double eye_depth = 0.0;   // ray parameter: eye-space depth (ray_depth)
  // Polygons the walk tested whose area contains the sample: not every polygon there, since the
  // walk stops at the nearest (the depth complexity is pipeline/depth_complexity.h's).
  std::uint32_t hits = 0;
};

struct RayWork {
  std::uint32_t nodes_visited = 0;
  std::uint32_t references_read = 0;    // leaf entries looked at
  std::uint32_t primitives_tested = 0;  // exact tests: entries whose box holds the pixel centre
};

// Each polygon's box in window space, wide enough that every sample it covers lies inside it:
// x, y from its snapped vertices (exact); z from its window depths, widened by how far its
// depth plane moves across the snapping (half a grid step in x and in y) for a margin.
Aabb window_box(const ScreenPolygon& polygon);

class ScreenRayCaster {
 public:
  ScreenRayCaster(const ScreenScene& scene, const ScreenTreeOptions& options = {});

  // The polygon seen at pixel (i, j)'s centre. `mailbox` is per-thread scratch (one slot per
  // polygon) so that a polygon referenced by several leaves is tested once per ray; `ray` must
  // grow by one for every call that uses the same mailbox.
  ScreenHit cast(int i, int j, std::vector<std::uint32_t>& mailbox, std::uint32_t ray,
                 RayWork& work) const;
  // The same, with its own scratch: for one-off queries (picking).
  ScreenHit cast(int i, int j, RayWork& work) const;

  const KdTree& tree() const { return tree_; }
  const ScreenScene& scene() const { return scene_; }
  double setup_ms() const { return setup_ms_; }  // bounds + tree + leaf records
  std::size_t memory_bytes() const;              // nodes, references, leaf records, planes

 private:
  // A leaf reference, 16 bytes, in leaf order (parallel to tree().primitive_indices()).
  struct LeafRef {
    static constexpr std::uint32_t kCoversBox = 1u << 31;
    std::uint32_t polygon = 0;  // index into the scene's polygons, | kCoversBox
    float z_near = 0.0f;        // nearest window depth of the polygon in the leaf, rounded down
    std::uint16_t col_first = 0, col_last = 0, row_first = 0, row_last = 0;  // pixel centres
    bool holds(int i, int j) const {
      return static_cast<unsigned>(i - col_first) <= static_cast<unsigned>(col_last - col_first) &&
             static_cast<unsigned>(j - row_first) <= static_cast<unsigned>(row_last - row_first);
    }
  };
  // What the depth decision reads of a polygon, in one cache line.
  struct RayPlane {
    glm::dvec3 eye_normal{0.0};
    double eye_offset = 0.0;
    DepthPlane depth;
    PolygonId id = kBackgroundId;
  };
  void make_leaf_refs(const SampleClipper& clipper, bool clipped, std::size_t begin,
                      std::size_t end);

  const ScreenScene& scene_;
  KdTree tree_;
  HugePageVector<LeafRef> refs_;
  HugePageVector<RayPlane> planes_;
  double setup_ms_ = 0.0;
};

// What is under a pixel, in world terms, for `workbench pick` and the GUI.
struct PickResult {
  ScreenHit hit;  // hit.hits: among the polygons the tree tested
  // Every polygon whose area contains the pixel centre (the depth complexity), counted by
  // testing them all: the tree's walk stops at the nearest.
  std::uint32_t polygons_containing_centre = 0;
  glm::dvec3 world_point{0.0};  // where the pixel centre's ray meets the polygon
  double distance = 0.0;        // from the eye to world_point
  RayWork work;
};
PickResult pick(const ScreenRayCaster& caster, int i, int j);

}  // namespace cgw
