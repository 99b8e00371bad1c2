// The fast world-space caster's tree (world_rays_fast.cpp): a bounding volume hierarchy over
// the triangles' boxes, built top down with the surface area heuristic evaluated at the
// borders of bins of the centroids (Wald, "On fast Construction of SAH-based Bounding Volume
// Hierarchies", 2007), then made four wide by pulling up, at each node, the grandchildren of
// its largest children until it has four. Boxes are in double; the caster rounds them outwards.
#pragma once

#include <cstdint>
#include <span>
#include <vector>

#include "accel/aabb.h"

namespace cgw {

struct WideBvhOptions {
  int leaf_size = 4;               // a node with this many primitives or fewer becomes a leaf
  int max_leaf = 8;                // a node with more is always split
  double traversal_cost = 1.0;     // SAH: visiting a node, relative to...
  double intersection_cost = 1.0;  // ...testing a packet of four primitives
  int bins = 16;
};

struct WideBvh {
  // A child: an inner node (its index into nodes), a leaf (first into order and count), or none.
  struct Child {
    Aabb box;
    std::uint32_t node = 0;
    std::uint32_t first = 0, count = 0;  // count > 0: a leaf
    bool empty = true;
  };
  struct Node {
    Child child[4];
  };
  std::vector<Node> nodes;           // 0: the root (whose children cover the scene)
  std::vector<std::uint32_t> order;  // the primitives, leaves' ranges into it
  int depth = 0;                     // of the four-wide tree, the root at depth 1
};

WideBvh build_wide_bvh(std::span<const Aabb> boxes, const WideBvhOptions& options = {});

}  // namespace cgw
