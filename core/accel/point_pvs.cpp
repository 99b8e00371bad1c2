#include "accel/point_pvs.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <limits>

#include "accel/screen_ray_caster.h"

namespace cgw {
namespace {

// Skipped only when the buffer is nearer by more than window-depth rounding could explain.
constexpr double kMargin = 1e-9;

class OcclusionWalk {
 public:
  OcclusionWalk(const ScreenScene& scene, const KdTree& tree, PointPvs& out)
      : scene_(scene),
        tree_(tree),
        out_(out),
        depth_(static_cast<std::size_t>(scene.width()) * static_cast<std::size_t>(scene.height()),
               std::numeric_limits<double>::infinity()),
        added_(scene.polygons.size(), false) {}

  void walk(std::uint32_t node, const Aabb& region) {
    ++out_.nodes_visited;
    if (hidden(region)) {
      ++out_.nodes_occluded;
      return;
    }
    const KdNode& n = tree_.nodes()[node];
    if (n.is_leaf()) {
      const auto prims = tree_.primitive_indices().subspan(n.index, n.count());
      // Nearest first, so that the nearer ones can hide the rest of the leaf.
      std::vector<std::uint32_t> order(prims.begin(), prims.end());
      std::sort(order.begin(), order.end(), [&](std::uint32_t a, std::uint32_t b) {
        return scene_.polygons[a].z_min < scene_.polygons[b].z_min;
      });
      for (std::uint32_t k : order) {
        if (added_[k]) continue;
        if (hidden(window_box(scene_.polygons[k]))) {
          ++out_.polygons_occluded;
          continue;
        }
        added_[k] = true;
        draw(scene_.polygons[k]);
      }
      return;
    }
    Aabb low = region, high = region;
    low.hi[n.axis()] = n.split;
    high.lo[n.axis()] = n.split;
    // Along depth the lower half is nearer; across the screen the order does not matter.
    walk(node + 1, low);
    walk(n.index, high);
  }

 private:
  // Pixel centres i + 0.5 in [lo, hi], clamped to the image: [first, last).
  static std::pair<int, int> centres_in(double lo, double hi, int size) {
    const int first = std::max(0, static_cast<int>(std::ceil(lo - 0.5)));
    const int last = std::min(size, static_cast<int>(std::floor(hi - 0.5)) + 1);
    return {first, last};
  }

  bool hidden(const Aabb& box) {
    const auto [i0, i1] = centres_in(box.lo.x, box.hi.x, scene_.width());
    const auto [j0, j1] = centres_in(box.lo.y, box.hi.y, scene_.height());
    const double nearest = box.lo.z - kMargin;
    for (int j = j0; j < j1; ++j) {
      for (int i = i0; i < i1; ++i) {
        ++out_.occlusion_samples;
        if (!(depth_[index(i, j)] < nearest)) return false;
      }
    }
    return true;  // also when the box covers no pixel centre at all
  }

  void draw(const ScreenPolygon& p) {
    for (int j = p.row_begin; j < p.row_end; ++j) {
      for (int i = p.col_begin; i < p.col_end; ++i) {
        if (!covers_sample(p.edges, i, j)) continue;
        ++out_.samples_drawn;
        double& d = depth_[index(i, j)];
        d = std::min(d, p.depth.at_pixel_centre(i, j));
      }
    }
  }

  std::size_t index(int i, int j) const {
    return static_cast<std::size_t>(j) * static_cast<std::size_t>(scene_.width()) +
           static_cast<std::size_t>(i);
  }

  const ScreenScene& scene_;
  const KdTree& tree_;
  PointPvs& out_;
  std::vector<double> depth_;
  std::vector<bool> added_;

 public:
  bool added(std::size_t k) const { return added_[k]; }
};

}  // namespace

PointPvs compute_point_pvs(const ScreenScene& scene) {
  const auto start = std::chrono::steady_clock::now();
  PointPvs out;
  const ScreenRayCaster caster(scene);
  const KdTree& tree = caster.tree();
  if (!tree.empty()) {
    OcclusionWalk walk(scene, tree, out);
    walk.walk(0, tree.bounds());
    for (std::size_t k = 0; k < scene.polygons.size(); ++k) {
      if (walk.added(k)) out.polygons.push_back(scene.polygons[k].id);
    }
    std::sort(out.polygons.begin(), out.polygons.end());
  }
  out.build_ms =
      std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count();
  return out;
}

}  // namespace cgw
