#include "accel/kdtree.h"

#include <algorithm>
#include <array>
#include <chrono>
#include <cmath>
#include <stdexcept>
#include <string>

namespace cgw {

std::string_view to_string(KdSplit split) { return split == KdSplit::sah ? "sah" : "median"; }

namespace {

constexpr int kBins = 32;  // SAH candidates per axis: bin boundaries, not every box face

struct SplitChoice {
  bool found = false;
  int axis = 0;
  double position = 0.0;
  double cost = 0.0;
};

double surface_area(const glm::dvec3& e) { return 2.0 * (e.x * e.y + e.y * e.z + e.z * e.x); }

}  // namespace

struct KdTree::Build {
  std::span<const Aabb> boxes;
  KdTreeOptions options;
  KdTree& tree;
  std::size_t cells_before = 0;  // pool cells that existed before this build
  std::uint64_t leaf_depth_sum = 0;

  SplitChoice sah_split(const Aabb& node, const std::vector<std::uint32_t>& prims) const {
    SplitChoice best;
    const double area = surface_area(node.extent());
    const double n = static_cast<double>(prims.size());
    best.cost = options.intersection_cost * n;  // the cost of stopping here
    if (!(area > 0.0)) return best;
    for (int axis = 0; axis < 3; ++axis) {
      const double lo = node.lo[axis], width = node.extent()[axis];
      if (!(width > 0.0) || width < options.min_split_extent[axis]) continue;
      std::array<std::uint32_t, kBins> starts{}, ends{};
      auto bin_of = [&](double x) {
        return std::clamp(static_cast<int>((x - lo) / width * kBins), 0, kBins - 1);
      };
      for (std::uint32_t p : prims) {
        ++starts[static_cast<std::size_t>(bin_of(std::max(boxes[p].lo[axis], lo)))];
        ++ends[static_cast<std::size_t>(bin_of(std::min(boxes[p].hi[axis], node.hi[axis])))];
      }
      // Boundary b: primitives starting in bins < b go left, those ending in bins >= b right.
      std::uint32_t left = 0, right = static_cast<std::uint32_t>(prims.size());
      for (int b = 1; b < kBins; ++b) {
        left += starts[static_cast<std::size_t>(b - 1)];
        right -= ends[static_cast<std::size_t>(b - 1)];
        const double position = lo + width * b / kBins;
        glm::dvec3 left_extent = node.extent(), right_extent = node.extent();
        left_extent[axis] = position - lo;
        right_extent[axis] = node.hi[axis] - position;
        const double cost =
            options.traversal_cost +
            options.intersection_cost *
                (surface_area(left_extent) * left + surface_area(right_extent) * right) / area;
        if (cost < best.cost) best = {true, axis, position, cost};
      }
    }
    return best;
  }

  SplitChoice median_split(const Aabb& node, const std::vector<std::uint32_t>& prims) const {
    int axis = -1;
    for (int a = 0; a < 3; ++a) {
      const double w = node.extent()[a];
      if (w > 0.0 && w >= options.min_split_extent[a] && (axis < 0 || w > node.extent()[axis])) axis = a;
    }
    if (axis < 0) return {};
    std::vector<double> centres;
    centres.reserve(prims.size());
    for (std::uint32_t p : prims) centres.push_back(boxes[p].centre()[axis]);
    const auto middle = centres.begin() + static_cast<std::ptrdiff_t>(centres.size() / 2);
    std::nth_element(centres.begin(), middle, centres.end());
    const double position = std::clamp(*middle, node.lo[axis], node.hi[axis]);
    const bool splits = position > node.lo[axis] && position < node.hi[axis];
    return {splits, axis, position, 0.0};
  }

  std::uint32_t new_node() {
    const auto index = static_cast<std::uint32_t>(tree.nodes_.size());
    if (tree.nodes_.size() < cells_before) {
      ++tree.stats_.pool_cells_reused;
    } else {
      ++tree.stats_.pool_cells_new;
    }
    tree.nodes_.emplace_back();
    return index;
  }

  void make_leaf(std::uint32_t node, const std::vector<std::uint32_t>& prims, int depth) {
    KdNode& n = tree.nodes_[node];
    n.index = static_cast<std::uint32_t>(tree.indices_.size());
    n.info = static_cast<std::uint32_t>(prims.size() << 2) | 3u;
    tree.indices_.insert(tree.indices_.end(), prims.begin(), prims.end());
    KdBuildStats& s = tree.stats_;
    ++s.leaves;
    if (prims.empty()) ++s.empty_leaves;
    s.max_depth = std::max(s.max_depth, depth);
    s.max_primitives_per_leaf = std::max<std::uint64_t>(s.max_primitives_per_leaf, prims.size());
    leaf_depth_sum += static_cast<std::uint64_t>(depth);
  }

  void build_node(std::uint32_t node, const Aabb& box, std::vector<std::uint32_t> prims,
                  int depth, int depth_bound) {
    if (prims.size() <= static_cast<std::size_t>(options.leaf_size) || depth >= depth_bound) {
      make_leaf(node, prims, depth);
      return;
    }
    const SplitChoice split =
        options.split == KdSplit::sah ? sah_split(box, prims) : median_split(box, prims);
    std::vector<std::uint32_t> left, right;
    if (split.found) {
      for (std::uint32_t p : prims) {
        const Aabb& b = boxes[p];
        const bool in_plane = b.lo[split.axis] == split.position && b.hi[split.axis] == split.position;
        if (b.lo[split.axis] < split.position || in_plane) left.push_back(p);
        if (b.hi[split.axis] > split.position || in_plane) right.push_back(p);
      }
    }
    // A split that leaves every primitive on both sides only adds work.
    if (!split.found || (left.size() == prims.size() && right.size() == prims.size())) {
      make_leaf(node, prims, depth);
      return;
    }
    prims = {};  // freed before the children grow
    Aabb left_box = box, right_box = box;
    left_box.hi[split.axis] = split.position;
    right_box.lo[split.axis] = split.position;
    const std::uint32_t left_node = new_node();
    build_node(left_node, left_box, std::move(left), depth + 1, depth_bound);
    const std::uint32_t right_node = new_node();
    build_node(right_node, right_box, std::move(right), depth + 1, depth_bound);
    KdNode& n = tree.nodes_[node];
    n.split = split.position;
    n.index = right_node;
    n.info = static_cast<std::uint32_t>(split.axis);
  }
};

void KdTree::build(std::span<const Aabb> boxes, const KdTreeOptions& options) {
  const auto start = std::chrono::steady_clock::now();
  if (boxes.size() >= (std::size_t{1} << 30)) {
    throw std::length_error("kd-tree: " + std::to_string(boxes.size()) +
                            " primitives is over the limit of 2^30");
  }
  const std::size_t cells_before = nodes_.capacity();
  const std::uint64_t builds = stats_.builds;
  nodes_.clear();  // keeps the pool's cells for this build
  indices_.clear();
  stats_ = {};
  stats_.builds = builds + 1;
  bounds_ = {};
  std::vector<std::uint32_t> all;
  all.reserve(boxes.size());
  for (std::uint32_t k = 0; k < boxes.size(); ++k) {
    if (boxes[k].empty()) continue;  // nothing to hit
    bounds_.extend(boxes[k]);
    all.push_back(k);
  }
  const double n = static_cast<double>(std::max<std::size_t>(all.size(), 1));
  int bound = options.max_depth > 0 ? options.max_depth
                                    : static_cast<int>(std::lround(8.0 + 1.3 * std::log2(n)));
  bound = std::min(bound, kMaxKdDepth);
  stats_.depth_bound = bound;
  Build b{boxes, options, *this, cells_before};
  if (!all.empty()) {
    const std::uint32_t root = b.new_node();
    b.build_node(root, bounds_, std::move(all), 0, bound);
  }
  stats_.nodes = nodes_.size();
  stats_.references = indices_.size();
  if (stats_.leaves > 0) {
    stats_.mean_leaf_depth = static_cast<double>(b.leaf_depth_sum) / static_cast<double>(stats_.leaves);
  }
  if (stats_.leaves > stats_.empty_leaves) {
    stats_.mean_primitives_per_leaf = static_cast<double>(indices_.size()) /
                                      static_cast<double>(stats_.leaves - stats_.empty_leaves);
  }
  stats_.build_ms =
      std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count();
}

}  // namespace cgw
