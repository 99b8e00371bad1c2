#include "accel/kdtree.h"

#include <algorithm>
#include <array>
#include <chrono>
#include <cmath>
#include <exception>
#include <limits>
#include <memory>
#include <new>
#include <span>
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
// The build's scratch is reserved (not touched) for this many entries per primitive: the
// root's, then both children's, both grandchildren's... along the path being built, about
// three times the primitives with the straddlers; growing past it copies it all.
constexpr std::size_t kArenaPerPrimitive = 4;
// The leaves' references are reserved (not touched) for this many per primitive.
constexpr std::size_t kReferencesPerPrimitive = 3;

struct SplitChoice {
  bool found = false;
  int axis = 0;
  double position = 0.0;
  double cost = 0.0;
};

// A reference under construction: the primitive, its bounds inside the current cell and the
// fraction of its bounds it fills (across the rays), 32 bytes.
struct Entry {
  KdBox box;
  std::uint32_t prim;
  float fill;
};
// The float at or below (above) x; beyond the float range, the largest float or infinity.
float round_down(double x) {
  constexpr double kMax = std::numeric_limits<float>::max();
  if (x > kMax) return std::numeric_limits<float>::max();
  if (x < -kMax) return -std::numeric_limits<float>::infinity();
  const auto f = static_cast<float>(x);
  return static_cast<double>(f) > x ? std::nextafter(f, -std::numeric_limits<float>::infinity())
                                    : f;
}
float round_up(double x) { return -round_down(-x); }

// The scratch grows by resize() without zeroing what is written over at once anyway.
template <typename T>
struct UninitialisedAllocator : HugePageAllocator<T> {
  UninitialisedAllocator() = default;
  template <typename U>
  UninitialisedAllocator(const UninitialisedAllocator<U>&) noexcept {}
  template <typename U>
  struct rebind {
    using other = UninitialisedAllocator<U>;
  };
  template <typename U>
  void construct(U* p) noexcept {
    ::new (static_cast<void*>(p)) U;
  }
  template <typename U, typename... Args>
  void construct(U* p, Args&&... args) {
    ::new (static_cast<void*>(p)) U(std::forward<Args>(args)...);
  }
};
using Arena = std::vector<Entry, UninitialisedAllocator<Entry>>;

Entry make_entry(const Aabb& b, const Entry& from) {
  return {KdBox::enclosing(b), from.prim, from.fill};
}

// How likely a ray through a cell of this extent is (up to a constant): its surface area for
// rays in any direction, its area across the rays for rays all along one axis.
double chance_measure(const glm::dvec3& e, int ray_axis) {
  if (ray_axis < 0) return 2.0 * (e.x * e.y + e.y * e.z + e.z * e.x);
  return e[(ray_axis + 1) % 3] * e[(ray_axis + 2) % 3];
}

Aabb intersection(const Aabb& a, const Aabb& b) {
  return {glm::max(a.lo, b.lo), glm::min(a.hi, b.hi)};
}

// One build's output: a subtree in depth-first order, its nodes and leaf references numbered
// from 0, and the tallies of its leaves. Subtrees built on other threads are spliced in.
struct Output {
  HugePageVector<KdNode> nodes;
  HugePageVector<std::uint32_t> indices;
  HugePageVector<KdBox> bounds;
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

KdBox KdBox::enclosing(const Aabb& b) {
  return {{round_down(b.lo.x), round_down(b.lo.y), round_down(b.lo.z)},
          {round_up(b.hi.x), round_up(b.hi.y), round_up(b.hi.z)}};
}

struct KdTree::Build {
  const KdTreeOptions& options;
  const KdClipper* clipper;
  int depth_bound = 0;

  // Candidate planes along one axis of a cell: boundaries of `count` bins of `width` from
  // `first`, on the split grid when there is one.
  struct Bins {
    double first = 0.0, width = 0.0, per_width = 0.0;
    int count = 0;
    int of(double x) const {
      return std::clamp(static_cast<int>(std::floor((x - first) * per_width)), 0, count - 1);
    }
  };
  Bins bins_for(double lo, double hi, double grid) const {
    const double width = hi - lo;
    Bins b{lo, width / kBins, 0.0, kBins};
    if (grid > 0.0) {
      b.first = std::floor(lo / grid) * grid;
      b.width = std::max(grid, std::ceil(width / kBins / grid) * grid);
      b.count = std::min(kBins, static_cast<int>(std::ceil((hi - b.first) / b.width)));
    }
    b.per_width = 1.0 / b.width;
    return b;
  }

  SplitChoice sah_split(const Aabb& node, std::span<const Entry> entries) const {
    SplitChoice best;
    const glm::dvec3 extent = node.extent();
    const double measure = chance_measure(extent, options.ray_axis);
    const double n = static_cast<double>(entries.size());
    best.cost = options.intersection_cost * n;  // the cost of stopping here
    if (!(measure > 0.0)) return best;
    for (int axis = 0; axis < 3; ++axis) {
      const double lo = node.lo[axis], hi = node.hi[axis], width = extent[axis];
      if (!(width > 0.0) || width < options.min_split_extent[axis]) continue;
      // Across the rays' axis a split never pays: both children lie on every ray, and hold
      // at least the node's primitives between them.
      if (axis == options.ray_axis) continue;
      const Bins bins = bins_for(lo, hi, options.split_grid[axis]);
      if (bins.count < 2) continue;
      std::array<std::uint32_t, kBins> starts{}, ends{};
      for (const Entry& e : entries) {
        ++starts[static_cast<std::size_t>(bins.of(std::max<double>(e.box.lo[axis], lo)))];
        ++ends[static_cast<std::size_t>(bins.of(std::min<double>(e.box.hi[axis], hi)))];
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
        const double left_chance = chance_measure(left_extent, options.ray_axis) / measure;
        const double right_chance = chance_measure(right_extent, options.ray_axis) / measure;
        const double cost = options.traversal_cost +
                            options.intersection_cost * (left_chance * left + right_chance * right);
        if (cost < best.cost) best = {true, axis, position, cost};
      }
    }
    return best;
  }

  SplitChoice median_split(const Aabb& node, std::span<const Entry> entries) const {
    int axis = -1;
    for (int a = 0; a < 3; ++a) {
      const double w = node.extent()[a];
      if (w > 0.0 && w >= options.min_split_extent[a] && (axis < 0 || w > node.extent()[axis]))
        axis = a;
    }
    if (axis < 0) return {};
    std::vector<double> centres;
    centres.reserve(entries.size());
    for (const Entry& e : entries)
      centres.push_back(0.5 * (static_cast<double>(e.box.lo[axis]) + e.box.hi[axis]));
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
  // (1 - (1 - c)^N) / c for N references each covering a fraction c of it (their mean: each
  // box's area across the rays over the leaf's, times how much of its box the primitive fills;
  // on a split grid each box counts one step wider, the pixel centres it spans), not all N.
  bool sorted_along_rays() const {
    return options.ray_axis >= 0 && options.leaf_order_axis == options.ray_axis;
  }
  template <typename Box>
  double across_rays(const Box& box) const {
    const int u = (options.ray_axis + 1) % 3, v = (options.ray_axis + 2) % 3;
    return (static_cast<double>(box.hi[u]) - box.lo[u] + options.split_grid[u]) *
           (static_cast<double>(box.hi[v]) - box.lo[v] + options.split_grid[v]);
  }
  // The fraction of `cell` (of area across the rays `area`) that the entry's box covers.
  double covered_fraction(const Entry& e, double area) const {
    return std::min(1.0, e.fill * across_rays(e.box) / area);
  }
  double sorted_leaf_cost(std::size_t count, double covered) const {
    const double n = static_cast<double>(count);
    if (count == 0) return 0.0;
    const double c = covered / n;
    const double reads = c > 0.0 ? std::min(n, (1.0 - std::pow(1.0 - c, n)) / c) : n;
    return options.intersection_cost * reads;
  }
  double sorted_leaf_cost(std::span<const Entry> entries, const Aabb& cell) const {
    const double area = across_rays(cell);
    if (!(area > 0.0)) return options.intersection_cost * static_cast<double>(entries.size());
    double covered = 0.0;
    for (const Entry& e : entries) covered += covered_fraction(e, area);
    return sorted_leaf_cost(entries.size(), covered);
  }

  // In the sorted-leaf model (one level of lookahead): is splitting cheaper than stopping?
  // Always, for leaves that are not sorted along the rays (the split search decided).
  bool split_pays(const Aabb& cell, const Aabb& left_cell, std::size_t left, double left_covered,
                  const Aabb& right_cell, std::size_t right, double right_covered,
                  double leaf_cost) const {
    const double area = across_rays(cell);
    if (!sorted_along_rays() || !(area > 0.0)) return true;
    return options.traversal_cost +
               across_rays(left_cell) / area * sorted_leaf_cost(left, left_covered) +
               across_rays(right_cell) / area * sorted_leaf_cost(right, right_covered) <
           leaf_cost;
  }

  void make_leaf(Output& out, std::uint32_t node, std::span<Entry> entries, int depth) const {
    if (options.leaf_order_axis >= 0) {
      const int a = options.leaf_order_axis;
      std::sort(entries.begin(), entries.end(), [a](const Entry& x, const Entry& y) {
        return x.box.lo[a] < y.box.lo[a] || (x.box.lo[a] == y.box.lo[a] && x.prim < y.prim);
      });
    }
    KdNode& n = out.nodes[node];
    n.index = static_cast<std::uint32_t>(out.indices.size());
    n.info = static_cast<std::uint32_t>(entries.size() << 2) | 3u;
    for (const Entry& e : entries) {
      out.indices.push_back(e.prim);
      if (options.keep_reference_bounds) out.bounds.push_back(e.box);
    }
    ++out.leaves;
    if (entries.empty()) ++out.empty_leaves;
    out.max_depth = std::max(out.max_depth, depth);
    out.max_primitives_per_leaf =
        std::max<std::uint64_t>(out.max_primitives_per_leaf, entries.size());
    out.leaf_depth_sum += static_cast<std::uint64_t>(depth);
  }

  // What a split would do, from the boxes alone (before any clipping, which only drops
  // references and shrinks boxes): the children's counts and their covered fractions.
  struct SplitEstimate {
    std::size_t left = 0, right = 0;
    double left_covered = 0.0, right_covered = 0.0;  // sums of covered_fraction()
  };
  static std::pair<bool, bool> sides(const KdBox& b, int a, double at) {
    const bool in_plane = b.lo[a] == at && b.hi[a] == at;
    return {b.lo[a] < at || in_plane, b.hi[a] > at || in_plane};
  }
  SplitEstimate estimate(std::span<const Entry> entries, const SplitChoice& split,
                         const Aabb& left_cell, const Aabb& right_cell) const {
    const int a = split.axis;
    const double at = split.position;
    const bool sorted = sorted_along_rays();
    const double left_area = sorted ? across_rays(left_cell) : 0.0,
                 right_area = sorted ? across_rays(right_cell) : 0.0;
    SplitEstimate e;
    for (const Entry& x : entries) {
      const auto [to_left, to_right] = sides(x.box, a, at);
      e.left += to_left;
      e.right += to_right;
      if (!sorted) continue;
      KdBox b = x.box;
      if (to_left) {
        b.hi[a] = std::min(b.hi[a], static_cast<float>(at));
        e.left_covered += std::min(1.0, x.fill * across_rays(b) / left_area);
      }
      if (to_right) {
        b = x.box;
        b.lo[a] = std::max(b.lo[a], static_cast<float>(at));
        e.right_covered += std::min(1.0, x.fill * across_rays(b) / right_area);
      }
    }
    return e;
  }

  struct Children {
    std::size_t right_begin = 0;  // the left child's entries end where the right child's begin
    double left_covered = 0.0, right_covered = 0.0;  // sums of covered_fraction(), after clipping
  };

  // Each entry of arena[begin, end) into the children it reaches, appended to the arena:
  // first the left child's entries, then the right's; a straddler into both, clipped to each
  // cell. At most `left_count` go left and `right_count` right.
  Children partition(Output& out, Arena& arena, std::size_t begin, std::size_t end,
                     std::size_t left_count, std::size_t right_count, const SplitChoice& split,
                     const Aabb& left_cell, const Aabb& right_cell) const {
    const int a = split.axis;
    const double at = split.position;
    const bool sorted = sorted_along_rays();
    const double left_area = sorted ? across_rays(left_cell) : 0.0,
                 right_area = sorted ? across_rays(right_cell) : 0.0;
    // Room for all of both children first, so that no entry moves while they are written.
    const std::size_t left_begin = arena.size();
    arena.resize(left_begin + left_count + right_count);
    std::size_t l = left_begin, r = left_begin + left_count;
    const std::size_t right_begin = r;
    Children c;
    auto put = [&](std::size_t& slot, const Entry& e, bool left) {
      arena[slot++] = e;
      if (sorted)
        (left ? c.left_covered : c.right_covered) +=
            covered_fraction(e, left ? left_area : right_area);
    };
    for (std::size_t k = begin; k < end; ++k) {
      const Entry& e = arena[k];
      const auto [to_left, to_right] = sides(e.box, a, at);
      if (!(to_left && to_right) || e.box.lo[a] == e.box.hi[a]) {
        if (to_left) put(l, e, true);
        if (to_right) put(r, e, false);
        continue;
      }
      for (const bool left : {true, false}) {
        const Aabb& cell = left ? left_cell : right_cell;
        // The clipper gets the bounds as they were, not cut to the cell: whether they reach out
        // of the cell's depth range tells it whether to cut in depth.
        Aabb b = e.box.aabb();
        if (clipper != nullptr) {
          ++out.clips;
          b = clipper->clip(e.prim, b, cell);
        }
        b = intersection(b, cell);
        if (b.empty()) {
          ++out.clipped_away;
        } else {
          put(left ? l : r, make_entry(b, e), left);
        }
      }
    }
    // Entries clipped away on the left leave a gap before the right child's: close it.
    const std::size_t gap = right_begin - l;
    if (gap > 0)
      std::copy(arena.begin() + static_cast<std::ptrdiff_t>(right_begin),
                arena.begin() + static_cast<std::ptrdiff_t>(r),
                arena.begin() + static_cast<std::ptrdiff_t>(l));
    arena.resize(r - gap);
    c.right_begin = l;
    return c;
  }

  // Builds node `node` over arena[begin, end); `leaf_cost` is what stopping here costs in the
  // sorted-leaf model (when sorted_along_rays()). The arena is scratch shared down the
  // recursion: children's entries are appended to it and dropped again on return, so that the
  // build allocates only while the arena grows to its high-water mark.
  void build_node(Output& out, Arena& arena, std::uint32_t node, const Aabb& cell,
                  std::size_t begin, std::size_t end, double leaf_cost, int depth,
                  int threads) const {
    const auto entries = [&arena](std::size_t from, std::size_t to) {
      return std::span<Entry>(arena.data() + from, to - from);
    };
    const std::size_t count = end - begin;
    if (count <= static_cast<std::size_t>(options.leaf_size) || depth >= depth_bound) {
      make_leaf(out, node, entries(begin, end), depth);
      return;
    }
    const SplitChoice split = options.split == KdSplit::sah
                                  ? sah_split(cell, entries(begin, end))
                                  : median_split(cell, entries(begin, end));
    if (!split.found) {
      make_leaf(out, node, entries(begin, end), depth);
      return;
    }
    Aabb left_cell = cell, right_cell = cell;
    left_cell.hi[split.axis] = split.position;
    right_cell.lo[split.axis] = split.position;
    // Boxes alone, before any clipping, say when a split cannot pay: then no clipping is spent
    // on a node that stays a leaf. (Clipping only drops references and shrinks boxes, which
    // makes children costlier in the sorted-leaf model, so the guess is the hopeful one.)
    const SplitEstimate guess = estimate(entries(begin, end), split, left_cell, right_cell);
    if ((guess.left == count && guess.right == count) ||  // all on both sides only adds work
        !split_pays(cell, left_cell, guess.left, guess.left_covered, right_cell, guess.right,
                    guess.right_covered, leaf_cost)) {
      make_leaf(out, node, entries(begin, end), depth);
      return;
    }
    const std::size_t mark = arena.size();
    const Children children =
        partition(out, arena, begin, end, guess.left, guess.right, split, left_cell, right_cell);
    const std::size_t left_begin = mark, left_end = children.right_begin;
    const std::size_t right_begin = children.right_begin, right_end = arena.size();
    const std::size_t left_count = left_end - left_begin, right_count = right_end - right_begin;
    if ((left_count == count && right_count == count) ||
        !split_pays(cell, left_cell, left_count, children.left_covered, right_cell, right_count,
                    children.right_covered, leaf_cost)) {
      arena.resize(mark);
      make_leaf(out, node, entries(begin, end), depth);
      return;
    }
    const double left_cost = sorted_leaf_cost(left_count, children.left_covered);
    const double right_cost = sorted_leaf_cost(right_count, children.right_covered);
    std::uint32_t right_node = 0;
    if (threads > 1 && count >= kParallelBuildMinimum) {
      // The right subtree on a thread of its own, from its own arena into its own output,
      // spliced in after the left one so that the layout stays depth first.
      Output right_out;
      Arena right_arena;
      right_arena.reserve(kArenaPerPrimitive * right_count);
      right_arena.assign(arena.begin() + static_cast<std::ptrdiff_t>(right_begin),
                         arena.begin() + static_cast<std::ptrdiff_t>(right_end));
      arena.resize(right_begin);
      std::exception_ptr failure;
      std::thread worker([&] {
        try {
          build_node(right_out, right_arena, right_out.new_node(), right_cell, 0, right_count,
                     right_cost, depth + 1, threads / 2);
        } catch (...) {
          failure = std::current_exception();
        }
      });
      try {
        build_node(out, arena, out.new_node(), left_cell, left_begin, left_end, left_cost,
                   depth + 1, threads - threads / 2);
      } catch (...) {
        worker.join();
        throw;
      }
      worker.join();
      if (failure) std::rethrow_exception(failure);
      right_node = out.splice(right_out);
    } else {
      build_node(out, arena, out.new_node(), left_cell, left_begin, left_end, left_cost, depth + 1,
                 1);
      right_node = out.new_node();
      build_node(out, arena, right_node, right_cell, right_begin, right_end, right_cost, depth + 1,
                 1);
    }
    arena.resize(mark);
    KdNode& n = out.nodes[node];
    n.split = split.position;
    n.index = right_node;
    n.info = static_cast<std::uint32_t>(split.axis);
  }
};

void KdTree::build(std::span<const Aabb> boxes, const KdTreeOptions& options,
                   const KdClipper* clipper, std::span<const float> fill) {
  std::vector<KdBox> enclosing(boxes.size());
  for (std::size_t k = 0; k < boxes.size(); ++k) enclosing[k] = KdBox::enclosing(boxes[k]);
  build(enclosing, options, clipper, fill);
}

void KdTree::build(std::span<const KdBox> boxes, const KdTreeOptions& options,
                   const KdClipper* clipper, std::span<const float> fill) {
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
  Arena arena;  // the root's entries first; the recursion's after them
  arena.reserve(kArenaPerPrimitive * boxes.size());
  for (std::uint32_t k = 0; k < boxes.size(); ++k) {
    const KdBox& b = boxes[k];
    if (b.lo.x > b.hi.x || b.lo.y > b.hi.y || b.lo.z > b.hi.z) continue;  // nothing to hit
    bounds_.extend(b.aabb());
    arena.push_back({b, k, fill.empty() ? 1.0f : std::clamp(fill[k], 0.0f, 1.0f)});
  }
  const std::size_t primitives = arena.size();
  const double n = static_cast<double>(std::max<std::size_t>(primitives, 1));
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
  if (primitives > 0) {
    out.indices.reserve(kReferencesPerPrimitive * primitives);
    if (options.keep_reference_bounds) out.bounds.reserve(kReferencesPerPrimitive * primitives);
    const double root_cost = b.sorted_along_rays()
                                 ? b.sorted_leaf_cost(std::span(arena.data(), primitives), bounds_)
                                 : 0.0;
    b.build_node(out, arena, out.new_node(), bounds_, 0, primitives, root_cost, 0,
                 stats_.build_threads);
  }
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
    s.mean_primitives_per_leaf =
        static_cast<double>(indices_.size()) / static_cast<double>(s.leaves - s.empty_leaves);
  }
  s.build_ms =
      std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count();
}

}  // namespace cgw
