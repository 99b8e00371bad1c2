#include "accel/screen_ray_caster.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <limits>
#include <stdexcept>
#include <string>

#include "accel/sample_clipper.h"
#include "common/bands.h"
#include "pipeline/depth_complexity.h"
#include "pipeline/ray_depth.h"

namespace cgw {
namespace {

// Window depths of two polygons closer than this are decided by the exact rule, never by the
// leaf order (window depth is rounded; its error is far below this).
constexpr double kDepthMargin = 1e-9;
// Fewer items than this are set up on one thread: a thread would cost more.
constexpr std::size_t kParallelSetupMinimum = 8192;

// work(begin, end) over [0, n) in contiguous chunks, one per thread (one thread for few items).
template <typename Work>
void in_chunks(int threads, std::size_t n, Work&& work) {
  const auto t = static_cast<std::size_t>(n < kParallelSetupMinimum ? 1 : threads);
  run_on_threads(static_cast<int>(t), [&](int k) {
    const auto c = static_cast<std::size_t>(k);
    work(n * c / t, n * (c + 1) / t);
  });
}

// Pixel centres c + 0.5 in [lo, hi] clamped to [0, size): [first, last], empty when first > last.
std::pair<int, int> centres_in(double lo, double hi, int size) {
  const double limit = static_cast<double>(size);
  return {std::max(0, static_cast<int>(std::ceil(std::clamp(lo - 0.5, -1.0, limit)))),
          std::min(size - 1, static_cast<int>(std::floor(std::clamp(hi - 0.5, -1.0, limit))))};
}

double ms_since(std::chrono::steady_clock::time_point start) {
  return std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start)
      .count();
}

}  // namespace

std::string_view to_string(KdCost cost) {
  return cost == KdCost::projected_area ? "projected-area" : "surface-area";
}
std::optional<KdCost> parse_kd_cost(std::string_view name) {
  if (name == "projected-area") return KdCost::projected_area;
  if (name == "surface-area") return KdCost::surface_area;
  return std::nullopt;
}
std::string_view to_string(KdClip clip) { return clip == KdClip::samples ? "samples" : "boxes"; }
std::optional<KdClip> parse_kd_clip(std::string_view name) {
  if (name == "samples") return KdClip::samples;
  if (name == "boxes") return KdClip::boxes;
  return std::nullopt;
}

Aabb window_box(const ScreenPolygon& polygon) {
  Aabb box;
  for (const FixedPoint& f : polygon.fixed) {
    box.extend(glm::dvec3(to_pixels(f.x), to_pixels(f.y), 0.0));
  }
  const double snap_slope =
      (std::abs(polygon.depth.dzdx) + std::abs(polygon.depth.dzdy)) / kSubpixelSteps;
  box.lo.z = polygon.z_min - snap_slope - kDepthMargin;
  box.hi.z = polygon.z_max + snap_slope + kDepthMargin;
  return box;
}

ScreenRayCaster::ScreenRayCaster(const ScreenScene& scene, const ScreenTreeOptions& options)
    : scene_(scene) {
  const auto start = std::chrono::steady_clock::now();
  if (scene.width() > kMaxRayCasterSide || scene.height() > kMaxRayCasterSide) {
    throw std::length_error("kd-tree ray casting: images up to " +
                            std::to_string(kMaxRayCasterSide) + " pixels a side, not " +
                            std::to_string(scene.width()) + "x" + std::to_string(scene.height()));
  }
  const bool clipped = options.clip == KdClip::samples;
  const SampleClipper clipper(scene);
  const std::size_t n = scene.polygons.size();
  const int threads = std::clamp(options.tree.build_threads, 1, kMaxKdBuildThreads);
  HugePageVector<KdBox> boxes(n);
  HugePageVector<float> fill(n);
  in_chunks(threads, n, [&](std::size_t begin, std::size_t end) {
    for (std::size_t k = begin; k < end; ++k) {
      const ScreenPolygon& p = scene.polygons[k];
      const Aabb box =
          clipped ? clipper.samples_bounds(static_cast<std::uint32_t>(k)) : window_box(p);
      boxes[k] = KdBox::enclosing(box);
      // How much of its box the polygon fills: its area over the pixel centres the box spans
      // (one more than its width and height), so that slivers do not count as covering it.
      const double area = std::abs(static_cast<double>(p.twice_signed_area)) /
                          (2.0 * kSubpixelSteps * kSubpixelSteps);
      const double spanned = (box.extent().x + 1.0) * (box.extent().y + 1.0);
      fill[k] = box.empty() ? 0.0f : static_cast<float>(std::min(1.0, area / spanned));
    }
  });
  KdTreeOptions o = options.tree;
  // Rays sit on pixel centres, one pixel apart in x and y: no cell narrower than that, and
  // every plane between two rows or columns of rays, never on one.
  o.min_split_extent = glm::max(o.min_split_extent, glm::dvec3(1.0, 1.0, 0.0));
  o.split_grid = glm::dvec3(1.0, 1.0, 0.0);
  o.ray_axis = options.cost == KdCost::projected_area ? 2 : -1;
  o.leaf_order_axis = 2;
  o.keep_reference_bounds = true;
  tree_.build(boxes, o, clipped ? &clipper : nullptr, fill);
  refs_.resize(tree_.primitive_indices().size());
  in_chunks(threads, refs_.size(), [&](std::size_t begin, std::size_t end) {
    make_leaf_refs(clipper, clipped, begin, end);
  });
  tree_.release_reference_bounds();
  planes_.resize(n);
  in_chunks(threads, n, [&](std::size_t begin, std::size_t end) {
    for (std::size_t k = begin; k < end; ++k) {
      const ScreenPolygon& p = scene.polygons[k];
      planes_[k] = {p.eye_normal, p.eye_offset, p.depth, p.id};
    }
  });
  setup_ms_ = ms_since(start);
}

void ScreenRayCaster::make_leaf_refs(const SampleClipper& clipper, bool clipped, std::size_t begin,
                                     std::size_t end) {
  const std::span<const std::uint32_t> prims = tree_.primitive_indices();
  const std::span<const KdBox> bounds = tree_.reference_bounds();
  for (std::size_t r = begin; r < end; ++r) {
    const std::uint32_t k = prims[r];
    const KdBox& b = bounds[r];
    LeafRef& ref = refs_[r];
    ref.polygon = k;
    ref.z_near = b.lo.z;  // a float already, rounded down from the clipped bounds
    auto [c0, c1] = centres_in(b.lo.x, b.hi.x, scene_.width());
    auto [r0, r1] = centres_in(b.lo.y, b.hi.y, scene_.height());
    // Clipped to its samples, a box lies inside the polygon's pixel bounds already, and a box
    // of one pixel holds a covered sample (SampleClipper): no need to look at the polygon.
    if (clipped && c0 == c1 && r0 == r1) {
      ref.col_first = ref.col_last = static_cast<std::uint16_t>(c0);
      ref.row_first = ref.row_last = static_cast<std::uint16_t>(r0);
      ref.polygon |= LeafRef::kCoversBox;
      continue;
    }
    const ScreenPolygon& p = scene_.polygons[k];
    c0 = std::max(c0, p.col_begin), c1 = std::min(c1, p.col_end - 1);
    r0 = std::max(r0, p.row_begin), r1 = std::min(r1, p.row_end - 1);
    if (c0 > c1 || r0 > r1) {  // no pixel centre: a last column no image has, so never held
      ref.col_first = ref.col_last = ref.row_first = ref.row_last = kMaxRayCasterSide;
      continue;
    }
    ref.col_first = static_cast<std::uint16_t>(c0), ref.col_last = static_cast<std::uint16_t>(c1);
    ref.row_first = static_cast<std::uint16_t>(r0), ref.row_last = static_cast<std::uint16_t>(r1);
    // A convex polygon that covers the box's corner centres covers all of it
    // (convex_on_grid()); a box of one row or column has only two corners. (Checked for small
    // boxes too: it costs the build a look at the polygon, which each ray through the box
    // would otherwise take; measured, 1e6 triangles trace a third slower without it.)
    const bool one_pixel = c0 == c1 && r0 == r1, line = c0 == c1 || r0 == r1;
    bool covers = false;
    if (one_pixel) {
      covers = covers_sample(p.edges, c0, r0);
    } else if (clipper.convex(k)) {
      covers = covers_sample(p.edges, c0, r0) && covers_sample(p.edges, c1, r1) &&
               (line || (covers_sample(p.edges, c1, r0) && covers_sample(p.edges, c0, r1)));
    }
    if (covers) ref.polygon |= LeafRef::kCoversBox;
  }
}

std::size_t ScreenRayCaster::memory_bytes() const {
  return tree_.nodes().size_bytes() + tree_.primitive_indices().size_bytes() +
         refs_.size() * sizeof(LeafRef) + planes_.size() * sizeof(RayPlane);
}

ScreenHit ScreenRayCaster::cast(int i, int j, std::vector<std::uint32_t>& mailbox,
                                std::uint32_t ray_number, RayWork& work) const {
  ScreenHit best;
  double best_window_depth = std::numeric_limits<double>::infinity();
  EyeRay ray{};
  bool have_ray = false;
  // A leaf holds a polygon once, so the first leaf needs no mailbox: it is written, for the
  // polygons tested there, only when the ray goes on to a second leaf.
  int leaves = 0;
  std::size_t first_leaf_begin = 0, first_leaf_end = 0;
  const std::uint32_t* const base = tree_.primitive_indices().data();
  auto visit = [&](std::span<const std::uint32_t> prims, double, double t1) {
    const auto begin = static_cast<std::size_t>(prims.data() - base);
    const std::size_t end = begin + prims.size();
    if (leaves == 1) {
      for (std::size_t r = first_leaf_begin; r < first_leaf_end; ++r) {
        if (refs_[r].holds(i, j)) mailbox[refs_[r].polygon & ~LeafRef::kCoversBox] = ray_number;
      }
    }
    const bool check_mailbox = leaves > 0;
    std::size_t r = begin;
    for (; r < end; ++r) {
      const LeafRef& ref = refs_[r];
      // Nearest first: once the best hit is before this reference, it is before the rest.
      if (best.id != kBackgroundId &&
          static_cast<double>(ref.z_near) > best_window_depth + kDepthMargin)
        break;
      ++work.references_read;
      if (!ref.holds(i, j)) continue;
      const std::uint32_t k = ref.polygon & ~LeafRef::kCoversBox;
      if (check_mailbox) {
        if (mailbox[k] == ray_number) continue;
        mailbox[k] = ray_number;
      }
      ++work.primitives_tested;
      if ((ref.polygon & LeafRef::kCoversBox) == 0 &&
          !covers_sample(scene_.polygons[k].edges, i, j))
        continue;
      ++best.hits;
      if (!have_ray) ray = sample_ray(scene_.view, i, j), have_ray = true;
      const RayPlane& p = planes_[k];
      const double s = ray_depth(p.eye_normal, p.eye_offset, ray);
      if (best.id == kBackgroundId || depth_wins(s, p.id, best.eye_depth, best.id)) {
        best.id = p.id;
        best.polygon = k;
        best.eye_depth = s;
        best_window_depth = p.depth.at_pixel_centre(i, j);
      }
    }
    if (leaves == 0) first_leaf_begin = begin, first_leaf_end = r;
    ++leaves;
    // Every polygon not yet tested lies in later leaves, at window depth >= t1 (less slack).
    return best.id != kBackgroundId && best_window_depth < t1 - kDepthMargin;
  };
  const glm::dvec3 origin(i + 0.5, j + 0.5, 0.0), direction(0.0, 0.0, 1.0);
  constexpr double kInfinity = std::numeric_limits<double>::infinity();
  work.nodes_visited += tree_.traverse(origin, direction, -kInfinity, kInfinity, visit);
  return best;
}

ScreenHit ScreenRayCaster::cast(int i, int j, RayWork& work) const {
  std::vector<std::uint32_t> mailbox(scene_.polygons.size(), 0);
  return cast(i, j, mailbox, 1, work);
}

PickResult pick(const ScreenRayCaster& caster, int i, int j) {
  PickResult result;
  result.hit = caster.cast(i, j, result.work);
  result.polygons_containing_centre = polygons_containing_sample(caster.scene(), i, j);
  if (result.hit.id == kBackgroundId) return result;
  const ViewTransform& vt = caster.scene().view;
  const EyeRay ray = sample_ray(vt, i, j);
  const glm::dvec3 eye_point = ray.origin + result.hit.eye_depth * ray.direction;
  // Eye space is the world moved by -eye and turned by R: world = eye + R^T * eye_point.
  result.world_point = vt.camera.eye + glm::transpose(glm::dmat3(vt.view)) * eye_point;
  result.distance = glm::length(eye_point);
  return result;
}

}  // namespace cgw
