#include "accel/kdtree.h"

#include <algorithm>
#include <array>
#include <chrono>
#include <cmath>
#include <exception>
#include <stdexcept>
#include <string>
#include <thread>

namespace cgw {

std::string_view to_string(KdSplit split) { return split == KdSplit::sah ? "sah" : "median"; }

namespace {

constexpr int kBins = 32;  // SAH candidates per axis: bin boundaries, not every box face
// A node with fewer references than this is built on the thread that reached it: below it a
// new thread costs more than the subtree.
constexpr std::size_t kParallelBuildMinimum = 8192;

struct SplitChoice {
  bool found = false;
  int axis = 0;
  double position = 0.0;
  double cost = 0.0;
};

// A reference under construction: the primitive and its bounds inside the current cell.
struct Entry {
  Aabb bounds;
  std::uint32_t prim = 0;
};

// How likely a ray through a cell of this extent is (up to a constant): its surface area for
// rays in any direction, its area across the rays for rays all along one axis.
double chance_measure(const glm::dvec3& e, int ray_axis) {
  if (ray_axis < 0) return 2.0 * (e.x * e.y + e.y * e.z + e.z * e.x);
  return e[(ray_axis + 1) % 3] * e[(ray_axis + 2) % 3];
}

Aabb intersection(const Aabb& a, const Aabb& b) { return {glm::max(a.lo, b.lo), glm::min(a.hi, b.hi)}; }

// One build's output: a subtree in depth-first order, its nodes and leaf references numbered
// from 0, and the tallies of its leaves. Subtrees built on other threads are spliced in.
struct Output {
  std::vector<KdNode> nodes;
  std::vector<std::uint32_t> indices;
  std::vector<Aabb> bounds;
  std::uint64_t leaves = 0, empty_leaves = 0, max_primitives_per_leaf = 0, leaf_depth_sum = 0;
  std::uint64_t clips = 0, clipped_away = 0;
  int max_depth = 0;

  std::uint32_t new_node() {
    nodes.emplace_back();
    return static_cast<std::uint32_t>(nodes.size() - 1);
  }
  // Appends `sub` (a subtree whose root is its node 0); returns where its root went.
  std::uint32_t splice(const Output& sub) {
    const auto node_base = static_cast<std::uint32_t>(nodes.size());
    const auto index_base = static_cast<std::uint32_t>(indices.size());
    for (KdNode n : sub.nodes) {
      n.index += n.is_leaf() ? index_base : node_base;
      nodes.push_back(n);
    }
    indices.insert(indices.end(), sub.indices.begin(), sub.indices.end());
    bounds.insert(bounds.end(), sub.bounds.begin(), sub.bounds.end());
    leaves += sub.leaves, empty_leaves += sub.empty_leaves, leaf_depth_sum += sub.leaf_depth_sum;
    max_primitives_per_leaf = std::max(max_primitives_per_leaf, sub.max_primitives_per_leaf);
    clips += sub.clips, clipped_away += sub.clipped_away;
    max_depth = std::max(max_depth, sub.max_depth);
    return node_base;
  }
};

}  // namespace

struct KdTree::Build {
  const KdTreeOptions& options;
  const KdClipper* clipper;
  int depth_bound = 0;

  // Candidate planes along one axis of a cell: boundaries of `count` bins of `width` from
  // `first`, on the split grid when there is one.
  struct Bins {
    double first = 0.0, width = 0.0;
    int count = 0;
    int of(double x) const {
      return std::clamp(static_cast<int>(std::floor((x - first) / width)), 0, count - 1);
    }
  };
  Bins bins_for(double lo, double hi, double grid) const {
    const double width = hi - lo;
    if (!(grid > 0.0)) return {lo, width / kBins, kBins};
    Bins b;
    b.first = std::floor(lo / grid) * grid;
    b.width = std::max(grid, std::ceil(width / kBins / grid) * grid);
    b.count = std::min(kBins, static_cast<int>(std::ceil((hi - b.first) / b.width)));
    return b;
  }

  SplitChoice sah_split(const Aabb& node, const std::vector<Entry>& entries) const {
    SplitChoice best;
    const glm::dvec3 extent = node.extent();
    const double measure = chance_measure(extent, options.ray_axis);
    const double n = static_cast<double>(entries.size());
    best.cost = options.intersection_cost * n;  // the cost of stopping here
    if (!(measure > 0.0)) return best;
    for (int axis = 0; axis < 3; ++axis) {
      const double lo = node.lo[axis], hi = node.hi[axis], width = extent[axis];
      if (!(width > 0.0) || width < options.min_split_extent[axis]) continue;
      const Bins bins = bins_for(lo, hi, options.split_grid[axis]);
      if (bins.count < 2) continue;
      std::array<std::uint32_t, kBins> starts{}, ends{};
      for (const Entry& e : entries) {
        ++starts[static_cast<std::size_t>(bins.of(std::max(e.bounds.lo[axis], lo)))];
        ++ends[static_cast<std::size_t>(bins.of(std::min(e.bounds.hi[axis], hi)))];
      }
      // Boundary b: primitives starting in bins < b go left, those ending in bins >= b right.
      std::uint32_t left = 0, right = static_cast<std::uint32_t>(entries.size());
      for (int b = 1; b < bins.count; ++b) {
        left += starts[static_cast<std::size_t>(b - 1)];
        right -= ends[static_cast<std::size_t>(b - 1)];
        const double position = bins.first + bins.width * b;
        if (!(position > lo && position < hi)) continue;
        glm::dvec3 left_extent = extent, right_extent = extent;
        left_extent[axis] = position - lo;
        right_extent[axis] = hi - position;
        // Along the rays' axis both children lie on every ray through the node.
        const double left_chance = axis == options.ray_axis ? 1.0 : chance_measure(left_extent, options.ray_axis) / measure;
        const double right_chance = axis == options.ray_axis ? 1.0 : chance_measure(right_extent, options.ray_axis) / measure;
        const double cost = options.traversal_cost +
                            options.intersection_cost * (left_chance * left + right_chance * right);
        if (cost < best.cost) best = {true, axis, position, cost};
      }
    }
    return best;
  }

  SplitChoice median_split(const Aabb& node, const std::vector<Entry>& entries) const {
    int axis = -1;
    for (int a = 0; a < 3; ++a) {
      const double w = node.extent()[a];
      if (w > 0.0 && w >= options.min_split_extent[a] && (axis < 0 || w > node.extent()[axis])) axis = a;
    }
    if (axis < 0) return {};
    std::vector<double> centres;
    centres.reserve(entries.size());
    for (const Entry& e : entries) centres.push_back(e.bounds.centre()[axis]);
    const auto middle = centres.begin() + static_cast<std::ptrdiff_t>(centres.size() / 2);
    std::nth_element(centres.begin(), middle, centres.end());
    double position = std::clamp(*middle, node.lo[axis], node.hi[axis]);
    const double grid = options.split_grid[axis];
    if (grid > 0.0) position = std::round(position / grid) * grid;
    const bool splits = position > node.lo[axis] && position < node.hi[axis];
    return {splits, axis, position, 0.0};
  }

  // Leaves sorted along the rays' axis: a ray reads a leaf's references nearest first and stops
  // at its first hit, so a leaf costs the references read until one covers the ray,
  // (1 - (1 - c)^N) / c for N references each covering a fraction c of it (their mean, from
  // their boxes' areas across the rays; on a split grid each box counts one step wider, the
  // pixel centres it spans), not all N.
  bool sorted_along_rays() const { return options.ray_axis >= 0 && options.leaf_order_axis == options.ray_axis; }
  double across_rays(const Aabb& box) const {
    const int u = (options.ray_axis + 1) % 3, v = (options.ray_axis + 2) % 3;
    return (box.hi[u] - box.lo[u] + options.split_grid[u]) * (box.hi[v] - box.lo[v] + options.split_grid[v]);
  }
  double sorted_leaf_cost(const std::vector<Entry>& entries, const Aabb& cell) const {
    const double n = static_cast<double>(entries.size()), area = across_rays(cell);
    if (entries.empty() || !(area > 0.0)) return options.intersection_cost * n;
    double covered = 0.0;
    for (const Entry& e : entries) covered += std::min(1.0, across_rays(e.bounds) / area);
    const double c = covered / n;
    const double reads = c > 0.0 ? std::min(n, (1.0 - std::pow(1.0 - c, n)) / c) : n;
    return options.intersection_cost * reads;
  }
  // One level of lookahead with that cost: is splitting cheaper than stopping here?
  bool split_pays_when_sorted(const std::vector<Entry>& entries, const Aabb& cell, const std::vector<Entry>& left,
                              const Aabb& left_cell, const std::vector<Entry>& right, const Aabb& right_cell) const {
    const double area = across_rays(cell);
    if (!(area > 0.0)) return true;
    const double split = options.traversal_cost + across_rays(left_cell) / area * sorted_leaf_cost(left, left_cell) +
                         across_rays(right_cell) / area * sorted_leaf_cost(right, right_cell);
    return split < sorted_leaf_cost(entries, cell);
  }

  void make_leaf(Output& out, std::uint32_t node, std::vector<Entry>& entries, int depth) const {
    if (options.leaf_order_axis >= 0) {
      const int a = options.leaf_order_axis;
      std::sort(entries.begin(), entries.end(), [a](const Entry& x, const Entry& y) {
        return x.bounds.lo[a] < y.bounds.lo[a] || (x.bounds.lo[a] == y.bounds.lo[a] && x.prim < y.prim);
      });
    }
    KdNode& n = out.nodes[node];
    n.index = static_cast<std::uint32_t>(out.indices.size());
    n.info = static_cast<std::uint32_t>(entries.size() << 2) | 3u;
    for (const Entry& e : entries) {
      out.indices.push_back(e.prim);
      if (options.keep_reference_bounds) out.bounds.push_back(e.bounds);
    }
    ++out.leaves;
    if (entries.empty()) ++out.empty_leaves;
    out.max_depth = std::max(out.max_depth, depth);
    out.max_primitives_per_leaf = std::max<std::uint64_t>(out.max_primitives_per_leaf, entries.size());
    out.leaf_depth_sum += static_cast<std::uint64_t>(depth);
  }

  // Each entry into the children it reaches: a straddler into both, clipped to each cell.
  void partition(Output& out, const std::vector<Entry>& entries, const SplitChoice& split,
                 const Aabb& left_cell, const Aabb& right_cell, std::vector<Entry>& left,
                 std::vector<Entry>& right) const {
    const int a = split.axis;
    const double at = split.position;
    std::size_t left_count = 0, right_count = 0;
    for (const Entry& e : entries) {
      const bool in_plane = e.bounds.lo[a] == at && e.bounds.hi[a] == at;
      left_count += e.bounds.lo[a] < at || in_plane;
      right_count += e.bounds.hi[a] > at || in_plane;
    }
    left.reserve(left_count);
    right.reserve(right_count);
    for (const Entry& e : entries) {
      const bool in_plane = e.bounds.lo[a] == at && e.bounds.hi[a] == at;
      const bool to_left = e.bounds.lo[a] < at || in_plane, to_right = e.bounds.hi[a] > at || in_plane;
      if (!(to_left && to_right) || in_plane) {
        if (to_left) left.push_back(e);
        if (to_right) right.push_back(e);
        continue;
      }
      for (auto [cell, side] : {std::pair{&left_cell, &left}, std::pair{&right_cell, &right}}) {
        Aabb b = intersection(e.bounds, *cell);
        if (clipper != nullptr) {
          ++out.clips;
          b = intersection(clipper->clip(e.prim, b, *cell), *cell);
        }
        if (b.empty()) {
          ++out.clipped_away;
        } else {
          side->push_back({b, e.prim});
        }
      }
    }
  }

  void build_node(Output& out, std::uint32_t node, const Aabb& cell, std::vector<Entry> entries,
                  int depth, int threads) const {
    if (entries.size() <= static_cast<std::size_t>(options.leaf_size) || depth >= depth_bound) {
      make_leaf(out, node, entries, depth);
      return;
    }
    const SplitChoice split =
        options.split == KdSplit::sah ? sah_split(cell, entries) : median_split(cell, entries);
    Aabb left_cell = cell, right_cell = cell;
    left_cell.hi[split.axis] = split.position;
    right_cell.lo[split.axis] = split.position;
    std::vector<Entry> left, right;
    if (split.found) partition(out, entries, split, left_cell, right_cell, left, right);
    // A split that leaves every primitive on both sides only adds work.
    if (!split.found || (left.size() == entries.size() && right.size() == entries.size()) ||
        (sorted_along_rays() && !split_pays_when_sorted(entries, cell, left, left_cell, right, right_cell))) {
      make_leaf(out, node, entries, depth);
      return;
    }
    const bool parallel = threads > 1 && entries.size() >= kParallelBuildMinimum;
    entries = {};  // freed before the children grow
    std::uint32_t right_node = 0;
    if (parallel) {
      // The right subtree on a thread of its own, into its own output, spliced in after the
      // left one so that the layout stays depth first.
      Output right_out;
      std::exception_ptr failure;
      std::thread worker([&] {
        try {
          build_node(right_out, right_out.new_node(), right_cell, std::move(right), depth + 1, threads / 2);
        } catch (...) {
          failure = std::current_exception();
        }
      });
      try {
        build_node(out, out.new_node(), left_cell, std::move(left), depth + 1, threads - threads / 2);
      } catch (...) {
        worker.join();
        throw;
      }
      worker.join();
      if (failure) std::rethrow_exception(failure);
      right_node = out.splice(right_out);
    } else {
      build_node(out, out.new_node(), left_cell, std::move(left), depth + 1, 1);
      right_node = out.new_node();
      build_node(out, right_node, right_cell, std::move(right), depth + 1, 1);
    }
    KdNode& n = out.nodes[node];
    n.split = split.position;
    n.index = right_node;
    n.info = static_cast<std::uint32_t>(split.axis);
  }
};

void KdTree::build(std::span<const Aabb> boxes, const KdTreeOptions& options, const KdClipper* clipper) {
  const auto start = std::chrono::steady_clock::now();
  if (boxes.size() >= (std::size_t{1} << 30)) {
    throw std::length_error("kd-tree: " + std::to_string(boxes.size()) +
                            " primitives is over the limit of 2^30");
  }
  const std::size_t cells_before = nodes_.capacity();
  const std::uint64_t builds = stats_.builds;
  stats_ = {};
  stats_.builds = builds + 1;
  stats_.build_threads = std::clamp(options.build_threads, 1, kMaxKdBuildThreads);
  bounds_ = {};
  std::vector<Entry> all;
  all.reserve(boxes.size());
  for (std::uint32_t k = 0; k < boxes.size(); ++k) {
    if (boxes[k].empty()) continue;  // nothing to hit
    bounds_.extend(boxes[k]);
    all.push_back({boxes[k], k});
  }
  const double n = static_cast<double>(std::max<std::size_t>(all.size(), 1));
  int bound = options.max_depth > 0 ? options.max_depth
                                    : static_cast<int>(std::lround(8.0 + 1.3 * std::log2(n)));
  bound = std::min(bound, kMaxKdDepth);
  stats_.depth_bound = bound;
  // The output starts from this tree's arrays: cleared, their cells kept (the pool).
  Output out;
  out.nodes = std::move(nodes_);
  out.indices = std::move(indices_);
  out.bounds = std::move(reference_bounds_);
  out.nodes.clear();
  out.indices.clear();
  out.bounds.clear();
  const Build b{options, clipper, bound};
  if (!all.empty()) b.build_node(out, out.new_node(), bounds_, std::move(all), 0, stats_.build_threads);
  nodes_ = std::move(out.nodes);
  indices_ = std::move(out.indices);
  reference_bounds_ = std::move(out.bounds);
  KdBuildStats& s = stats_;
  s.nodes = nodes_.size();
  s.pool_cells_reused = std::min<std::uint64_t>(s.nodes, cells_before);
  s.pool_cells_new = s.nodes - s.pool_cells_reused;
  s.references = indices_.size();
  s.leaves = out.leaves, s.empty_leaves = out.empty_leaves, s.max_depth = out.max_depth;
  s.max_primitives_per_leaf = out.max_primitives_per_leaf;
  s.clips = out.clips, s.clipped_away = out.clipped_away;
  if (s.leaves > 0) {
    s.mean_leaf_depth = static_cast<double>(out.leaf_depth_sum) / static_cast<double>(s.leaves);
  }
  if (s.leaves > s.empty_leaves) {
    s.mean_primitives_per_leaf = static_cast<double>(indices_.size()) /
                                 static_cast<double>(s.leaves - s.empty_leaves);
  }
  s.build_ms = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count();
}

}  // namespace cgw
