// The fast caster's four-wide BVH (world_rays_fast_bvh.h).
#include "accel/world_rays_fast_bvh.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace cgw {
namespace {

// Beyond this depth of the binary tree, nodes are split at the median of the longest axis, so
// that the height stays bounded (the caster's stack is fixed).
constexpr int kSahDepth = 40;

struct Binary {
  Aabb box;
  std::uint32_t left = 0, right = 0;
  std::uint32_t first = 0, count = 0;  // count > 0: a leaf
};

struct Builder {
  std::span<const Aabb> boxes;
  WideBvhOptions options;
  std::vector<glm::dvec3> centroid;
  std::vector<std::uint32_t> order;
  std::vector<Binary> nodes;

  double packets(std::uint32_t n) const { return std::ceil(n / 4.0); }

  std::uint32_t build(std::uint32_t first, std::uint32_t count, int depth) {
    const auto index = static_cast<std::uint32_t>(nodes.size());
    nodes.emplace_back();
    Aabb box, cbox;
    for (std::uint32_t k = first; k < first + count; ++k) {
      box.extend(boxes[order[k]]);
      cbox.extend(centroid[order[k]]);
    }
    nodes[index].box = box;
    auto leaf = [&] {
      nodes[index].first = first, nodes[index].count = count;
      return index;
    };
    if (count <= static_cast<std::uint32_t>(options.leaf_size)) return leaf();
    std::uint32_t* begin = order.data() + first;
    std::uint32_t* end = begin + count;
    std::uint32_t* mid = nullptr;
    const int axis_long = cbox.longest_axis();
    if (!(cbox.extent()[axis_long] > 0.0)) {
      if (count <= static_cast<std::uint32_t>(options.max_leaf)) return leaf();
      mid = begin + count / 2;  // all centroids equal: halves
    } else if (depth >= kSahDepth) {
      mid = begin + count / 2;
      std::nth_element(begin, mid, end, [&](std::uint32_t a, std::uint32_t b) {
        return centroid[a][axis_long] < centroid[b][axis_long];
      });
    } else {
      const int bins = options.bins;
      double best_cost = std::numeric_limits<double>::infinity();
      int best_axis = -1, best_split = 0;
      std::vector<Aabb> bin_box(static_cast<std::size_t>(bins));
      std::vector<std::uint32_t> bin_count(static_cast<std::size_t>(bins));
      std::vector<double> right_area(static_cast<std::size_t>(bins));
      std::vector<std::uint32_t> right_count(static_cast<std::size_t>(bins));
      for (int axis = 0; axis < 3; ++axis) {
        const double lo = cbox.lo[axis], extent = cbox.extent()[axis];
        if (!(extent > 0.0)) continue;
        const double scale = bins / extent;
        std::fill(bin_box.begin(), bin_box.end(), Aabb{});
        std::fill(bin_count.begin(), bin_count.end(), 0u);
        for (std::uint32_t* p = begin; p != end; ++p) {
          const int b = std::min(bins - 1, static_cast<int>((centroid[*p][axis] - lo) * scale));
          bin_box[static_cast<std::size_t>(b)].extend(boxes[*p]);
          ++bin_count[static_cast<std::size_t>(b)];
        }
        Aabb acc;
        std::uint32_t n = 0;
        for (int b = bins - 1; b > 0; --b) {
          acc.extend(bin_box[static_cast<std::size_t>(b)]);
          n += bin_count[static_cast<std::size_t>(b)];
          right_area[static_cast<std::size_t>(b)] = acc.surface_area();
          right_count[static_cast<std::size_t>(b)] = n;
        }
        acc = Aabb{};
        n = 0;
        for (int b = 0; b < bins - 1; ++b) {
          acc.extend(bin_box[static_cast<std::size_t>(b)]);
          n += bin_count[static_cast<std::size_t>(b)];
          const std::uint32_t rn = right_count[static_cast<std::size_t>(b + 1)];
          if (n == 0 || rn == 0) continue;
          const double cost = acc.surface_area() * packets(n) +
                              right_area[static_cast<std::size_t>(b + 1)] * packets(rn);
          if (cost < best_cost) best_cost = cost, best_axis = axis, best_split = b + 1;
        }
      }
      const double area = box.surface_area();
      const double leaf_cost = options.intersection_cost * packets(count);
      const double split_cost =
          options.traversal_cost +
          (area > 0.0 ? options.intersection_cost * best_cost / area : leaf_cost);
      if (best_axis < 0 ||
          (split_cost >= leaf_cost && count <= static_cast<std::uint32_t>(options.max_leaf))) {
        if (best_axis < 0 && count > static_cast<std::uint32_t>(options.max_leaf)) {
          mid = begin + count / 2;
        } else {
          return leaf();
        }
      } else {
        const double lo = cbox.lo[best_axis], scale = bins / cbox.extent()[best_axis];
        mid = std::partition(begin, end, [&](std::uint32_t p) {
          return std::min(bins - 1, static_cast<int>((centroid[p][best_axis] - lo) * scale)) <
                 best_split;
        });
        if (mid == begin || mid == end) mid = begin + count / 2;
      }
    }
    const auto left_count = static_cast<std::uint32_t>(mid - begin);
    const std::uint32_t left = build(first, left_count, depth + 1);
    const std::uint32_t right = build(first + left_count, count - left_count, depth + 1);
    nodes[index].left = left, nodes[index].right = right;
    return index;
  }
};

WideBvh::Child child_of(const Binary& b, std::uint32_t index) {
  WideBvh::Child c;
  c.box = b.box, c.empty = false;
  if (b.count > 0) {
    c.first = b.first, c.count = b.count;
  } else {
    c.node = index;  // the binary index for now
  }
  return c;
}

// The binary node `index` (not a leaf) as a four-wide node, and its inner children after it.
std::uint32_t widen(const std::vector<Binary>& binary, std::uint32_t index, WideBvh& out,
                    int depth) {
  out.depth = std::max(out.depth, depth);
  const auto w = static_cast<std::uint32_t>(out.nodes.size());
  out.nodes.emplace_back();
  const Binary& b = binary[index];
  WideBvh::Child children[4];
  int n = 0;
  children[n++] = child_of(binary[b.left], b.left);
  children[n++] = child_of(binary[b.right], b.right);
  while (n < 4) {
    // Open the inner child of the largest area.
    int pick = -1;
    double area = -1.0;
    for (int k = 0; k < n; ++k) {
      if (children[k].count == 0 && children[k].box.surface_area() > area)
        area = children[k].box.surface_area(), pick = k;
    }
    if (pick < 0) break;
    const Binary& o = binary[children[pick].node];
    children[pick] = child_of(binary[o.left], o.left);
    children[n++] = child_of(binary[o.right], o.right);
  }
  for (int k = 0; k < n; ++k) {
    if (children[k].count == 0) children[k].node = widen(binary, children[k].node, out, depth + 1);
    out.nodes[w].child[k] = children[k];
  }
  return w;
}

}  // namespace

WideBvh build_wide_bvh(std::span<const Aabb> boxes, const WideBvhOptions& options) {
  WideBvh out;
  if (boxes.empty()) return out;
  Builder b;
  b.boxes = boxes, b.options = options;
  b.centroid.reserve(boxes.size());
  for (const Aabb& box : boxes) b.centroid.push_back(box.centre());
  b.order.resize(boxes.size());
  for (std::uint32_t k = 0; k < boxes.size(); ++k) b.order[k] = k;
  b.nodes.reserve(2 * boxes.size() / static_cast<std::size_t>(std::max(1, options.leaf_size)) + 1);
  b.build(0, static_cast<std::uint32_t>(boxes.size()), 0);
  if (b.nodes[0].count > 0) {
    // A root leaf: one wide node holding it.
    out.nodes.emplace_back();
    out.nodes[0].child[0] = child_of(b.nodes[0], 0);
    out.depth = 1;
  } else {
    widen(b.nodes, 0, out, 1);
  }
  out.order = std::move(b.order);
  return out;
}

}  // namespace cgw
