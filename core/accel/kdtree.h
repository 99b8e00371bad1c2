// A kd-tree over primitive bounding boxes, for ray casting, picking and (later) ray tracing.
//
// The course's three build strategies are each a visible part of it:
//  * keep it balanced: the split is chosen by the surface-area heuristic (SAH, binned), which
//    balances the expected cost of the two children, or by the median (`KdSplit::median`),
//    which balances their primitive counts;
//  * bound its height: no leaf deeper than max_depth, by default 8 + 1.3 log2 N;
//  * recycle its memory: nodes live in one flat array, a pool that build() clears but keeps,
//    so rebuilding the tree for a moving object reuses the cells (counted).
//
// Primitives whose box straddles a split plane are referenced from both children; a
// primitive lying in the plane too. With a KdClipper a straddler is clipped to each child's
// cell ("perfect splits", Havran 2000; Wald & Havran 2006): deeper levels bin and split its
// clipped bounds, and a child that the primitive only meets with its box, not with itself,
// does not get it. Traversal visits leaves front to back along the ray and lets the caller
// stop once its nearest hit is closer than the next leaf.
#pragma once

#include <cstdint>
#include <span>
#include <string_view>
#include <vector>

#include "accel/aabb.h"
#include "common/huge_pages.h"

namespace cgw {

enum class KdSplit { sah, median };
std::string_view to_string(KdSplit split);

struct KdTreeOptions {
  KdSplit split = KdSplit::sah;
  int max_depth = 0;               // 0: 8 + 1.3 log2 N (the height bound); at most kMaxKdDepth
  int leaf_size = 2;               // a node with this many primitives or fewer becomes a leaf
  double traversal_cost = 1.0;     // SAH: cost of visiting a node, relative to...
  double intersection_cost = 1.5;  // ...testing one primitive
  // No split across an axis along which the node is narrower than this. Rays sampled on a
  // grid (pixel centres, one pixel apart) gain nothing from cells finer than the grid, and
  // overlapping primitives would be copied into ever more of them.
  glm::dvec3 min_split_extent{0.0};
  // Candidate planes along an axis are rounded to multiples of this (0: anywhere). For rays
  // on pixel centres, 1 puts every plane between two columns or rows of rays.
  glm::dvec3 split_grid{0.0};
  // -1: rays in any direction; the chance that a ray through a node visits a child is the
  // ratio of their surface areas (SAH). 0, 1 or 2: every ray runs along this axis; the chance
  // is the ratio of their areas projected along it (projected-area heuristic), and a split
  // across the axis is visited by every ray through the node on both sides.
  int ray_axis = -1;
  // -1: leaf references in build order. 0..2: sorted by the low end of their (clipped) bounds
  // along this axis, so that a ray along it can stop inside a leaf.
  int leaf_order_axis = -1;
  bool keep_reference_bounds = false;  // reference_bounds(): each reference's clipped box
  // Threads building subtrees side by side (1: all on the caller's thread). The two children
  // of a node are built in parallel while threads are left and the node is large.
  int build_threads = 1;
};
inline constexpr int kMaxKdDepth = 64;
inline constexpr int kMaxKdBuildThreads = 16;

// Perfect splits: where a primitive lies inside a cell. Called from several threads when
// build_threads > 1, so it must not change shared state.
class KdClipper {
 public:
  virtual ~KdClipper() = default;
  // The bounds of the part of primitive `prim` (bounded so far by `bounds`, which may reach
  // out of the cell) inside `cell`; an empty box when no part of it is. May be larger than the
  // exact part (conservative), never smaller: a ray that meets the primitive inside the cell
  // must meet the box.
  virtual Aabb clip(std::uint32_t prim, const Aabb& bounds, const Aabb& cell) const = 0;
};

// A box in floats, rounded outwards from the box it stands for (it only ever grows, which
// costs a little precision and never a ray): how the build holds references, 24 bytes.
struct KdBox {
  glm::vec3 lo{0.0f}, hi{0.0f};
  static KdBox enclosing(const Aabb& box);
  Aabb aabb() const { return {glm::dvec3(lo), glm::dvec3(hi)}; }
};

// 16 bytes: an interior node's right child and split, or a leaf's range of primitive indices.
// The left child of interior node k is node k + 1 (depth-first layout).
struct KdNode {
  double split = 0.0;
  std::uint32_t index = 0;  // interior: right child; leaf: first entry in primitive_indices()
  std::uint32_t info = 0;   // low 2 bits: split axis, 3 = leaf; leaf: count << 2
  bool is_leaf() const { return (info & 3u) == 3u; }
  int axis() const { return static_cast<int>(info & 3u); }
  std::uint32_t count() const { return info >> 2; }
};

struct KdBuildStats {
  double build_ms = 0.0;
  std::uint64_t nodes = 0, leaves = 0, empty_leaves = 0;
  int max_depth = 0;    // deepest leaf
  int depth_bound = 0;  // the bound it was built under
  double mean_leaf_depth = 0.0;
  double mean_primitives_per_leaf = 0.0;  // over non-empty leaves
  std::uint64_t max_primitives_per_leaf = 0;
  std::uint64_t references = 0;         // primitive entries in leaves (straddlers count twice)
  std::uint64_t clips = 0;              // KdClipper calls (perfect splits)
  std::uint64_t clipped_away = 0;       // straddlers a child did not get: box, not primitive
  std::uint64_t pool_cells_reused = 0;  // nodes built into cells kept from the last build
  std::uint64_t pool_cells_new = 0;     // nodes that needed the pool to grow
  std::uint64_t builds = 0;             // how many times this tree has been built
  int build_threads = 1;                // threads that built subtrees
};

class KdTree {
 public:
  // Builds (or rebuilds, recycling the node pool) over `boxes`; primitive k is boxes[k].
  // With a clipper, straddling primitives are clipped to each child (perfect splits).
  // fill[k], when given: the fraction of its box that primitive k covers across the rays (the
  // sorted-leaf cost's chance that it stops a ray through its box); 1 when not given.
  void build(std::span<const Aabb> boxes, const KdTreeOptions& options = {},
             const KdClipper* clipper = nullptr, std::span<const float> fill = {});
  // The same from boxes in floats (rounded outwards), as the build holds them.
  void build(std::span<const KdBox> boxes, const KdTreeOptions& options = {},
             const KdClipper* clipper = nullptr, std::span<const float> fill = {});

  const Aabb& bounds() const { return bounds_; }
  std::span<const KdNode> nodes() const { return nodes_; }
  std::span<const std::uint32_t> primitive_indices() const { return indices_; }
  // Parallel to primitive_indices(): each reference's bounds inside its leaf (empty unless
  // KdTreeOptions::keep_reference_bounds).
  std::span<const KdBox> reference_bounds() const { return reference_bounds_; }
  void release_reference_bounds() { reference_bounds_ = {}; }
  const KdBuildStats& stats() const { return stats_; }
  bool empty() const { return nodes_.empty(); }

  // Visits the leaves the ray origin + t d, t in [t_min, t_max], passes through, nearest first.
  // visit(primitives, t0, t1) gets the leaf's primitives and the ray's extent in the leaf, and
  // returns true to stop (its nearest hit is before t1: no later leaf can hold a nearer one).
  // Returns the number of nodes visited. Extents are widened by `slack` so that rounding in a
  // split distance never skips a leaf the ray really enters.
  template <typename Visit>
  std::uint32_t traverse(const glm::dvec3& origin, const glm::dvec3& direction, double t_min,
                         double t_max, Visit&& visit, double slack = 1e-12) const;

 private:
  struct Build;
  HugePageVector<KdNode> nodes_;
  HugePageVector<std::uint32_t> indices_;
  HugePageVector<KdBox> reference_bounds_;
  Aabb bounds_;
  KdBuildStats stats_;
};

template <typename Visit>
std::uint32_t KdTree::traverse(const glm::dvec3& origin, const glm::dvec3& direction, double t_min,
                               double t_max, Visit&& visit, double slack) const {
  if (nodes_.empty()) return 0;
  const glm::dvec3 inv = 1.0 / direction;  // +-inf for a zero component; ray_box handles it
  double t0 = 0.0, t1 = 0.0;
  if (!ray_box(bounds_, origin, inv, direction, t_min, t_max, t0, t1)) return 0;
  struct Pending {
    std::uint32_t node;
    double t0, t1;
  };
  Pending stack[kMaxKdDepth + 1];
  int top = 0;
  std::uint32_t node = 0, visited = 0;
  for (;;) {
    ++visited;
    const KdNode& n = nodes_[node];
    if (n.is_leaf()) {
      const std::span<const std::uint32_t> prims(indices_.data() + n.index, n.count());
      if (visit(prims, t0, t1) || top == 0) break;
      --top;
      node = stack[top].node, t0 = stack[top].t0, t1 = stack[top].t1;
      continue;
    }
    const int a = n.axis();
    const std::uint32_t left = node + 1, right = n.index;
    const double o = origin[a], d = direction[a];
    if (d == 0.0) {
      // Parallel to the plane: the ray stays on its origin's side; in the plane, both sides.
      if (o < n.split) {
        node = left;
      } else if (o > n.split) {
        node = right;
      } else {
        stack[top++] = {right, t0, t1};
        node = left;
      }
      continue;
    }
    // Along the ray the coordinate runs from one side of the plane to the other: for t before
    // t_split the ray is on the side it comes from (left when d > 0), after it on the other.
    const double t_split = (n.split - o) * inv[a];
    const std::uint32_t before = d > 0.0 ? left : right, after = d > 0.0 ? right : left;
    const double margin = slack * (1.0 + std::abs(t_split));
    if (t_split > t1 + margin) {
      node = before;
    } else if (t_split < t0 - margin) {
      node = after;
    } else {
      stack[top++] = {after, std::max(t0, t_split - margin), t1};
      node = before;
      t1 = std::min(t1, t_split + margin);
    }
  }
  return visited;
}

}  // namespace cgw
