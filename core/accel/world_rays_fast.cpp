// The fast world-space caster, "bvh-fast" (world_rays_fast.h): the readable kd-tree caster's
// answers (world_rays.cpp), found through a tree laid out for speed, with the readable
// double-precision test kept as the judge of every hit. In the order a ray is answered:
//  1. the same triangles in a four-wide bounding volume hierarchy (world_rays_fast_bvh.h:
//     binned SAH, leaves of up to 8 triangles), stored compactly: each node the four children's
//     boxes in float, rounded outwards, side by side, in coordinates centred on the scene (so
//     that a scene far from the origin keeps float's precision); each leaf's triangles as
//     packets of four, a, b - a and c - a in float, side by side (one lane per triangle); and
//     the double records again in lane order, a cold array only the double test reads;
//  2. the walk in float, four boxes at a time, with the inverse direction computed once, a
//     fixed stack, and every slab distance widened by a bound on float's rounding (plane,
//     origin and inverse direction), so that the float walk enters every box the exact ray
//     enters; the nearest child first for the closest hit, any order for occlusion, the
//     children hit prefetched together;
//  3. a float test of four triangles at once (Möller–Trumbore with the edges precomputed), each
//     of its sums carrying an error bound: a lane is a clear miss only when an edge function
//     or t is outside the triangle or the interval by more than the bound, and a clear hit
//     (occlusion only) only when all are inside by more than it;
//  4. every other lane — near an edge or a vertex, near t_min or t_max, near a tie in t with
//     the nearest hit so far, seen edge on — goes to the readable watertight test in double
//     (world_triangle_test.h), which alone decides the hit and gives t and the barycentrics;
//  5. the nearest by the readable tie rule, a pending box skipped once its widened entry lies
//     after it, and the hit filled in by the same code as the readable casters.
// Why the answers are identical: a clear miss is a triangle the double test misses too, since
// the float values differ from the exact ones by less than the bound and the double test's by
// far less (2^-53 against 2^-24); everything else the double test judges itself; a box is
// skipped only when its (widened) entry lies after the nearest hit (rounded up), so no hit
// tied with it is lost; and every triangle is in exactly one leaf and the tie rule is a total
// order, so the order in which leaves are visited cannot change the answer.
#include "accel/world_rays_fast.h"

#include <algorithm>
#include <bit>
#include <cassert>
#include <cmath>
#include <limits>

#include "accel/world_rays_detail.h"
#include "accel/world_rays_fast_bvh.h"
#include "accel/world_triangle_test.h"

namespace cgw {
namespace {

using world_rays_detail::Nearest;
using world_rays_detail::TriangleRecord;

using v4f = float __attribute__((vector_size(16)));
using v4i = std::int32_t __attribute__((vector_size(16)));
constexpr std::uint32_t kLanes = 4;

// Float's unit roundoff.
constexpr float kUnitRoundoff = 0x1p-24f;
// The float test's error bounds, in units of the roundoff times the magnitudes involved: the
// rounding of the inputs (one each) and of a triple product (up to five) make about 8; four
// times that leaves room for the bounds' own rounding and for the double test's error.
constexpr float kTestErrorBound = 32.0f * kUnitRoundoff;
// The comparison of t against an interval end: the rounding of a product and a difference.
constexpr float kCompareErrorBound = 4.0f * kUnitRoundoff;
// The walk's: a slab distance (plane, origin, difference, inverse, product) is within about
// 5 roundoffs of the exact one; the widening is three times that.
constexpr float kWalkErrorBound = 16.0f * kUnitRoundoff;
// The tree's leaves and the SAH's costs (world_rays_fast_bvh.h): on the bench, leaves of 2-4 or
// of 4-12 triangles and a packet test costing 0.7-2 node visits were no faster.
constexpr int kLeafSize = 4;
constexpr int kMaxLeaf = 8;
constexpr double kTraversalCost = 1.0;
constexpr double kIntersectionCost = 1.0;
// The four-wide tree is at most this deep (world_rays_fast_bvh.cpp: 40 levels of SAH, then
// median splits, each level of the binary tree at most one of the wide one); the walk's stack
// holds three pending children per level.
constexpr int kMaxWideDepth = 80;
// A direction component below this, relative to the largest, is walked as parallel to the
// planes across it (its inverse would not fit in a float).
constexpr double kParallel = 0x1p-60;

// Four children's boxes (centred, rounded outwards) side by side, and what each is: an inner
// node (its index), a leaf (kLeafBit | first packet << 4 | triangle count) or none (kNoChild).
struct alignas(16) WideNode {
  v4f plane[6];  // lo along x, y, z, then hi
  v4i child;
};
constexpr std::uint32_t kLeafBit = 0x80000000u;
constexpr std::int32_t kNoChild = -1;
// Four triangles of one leaf, in float, centred; a lane past the leaf's count is zero.
struct alignas(16) Packet {
  v4f ax, ay, az;     // vertex a
  v4f e1x, e1y, e1z;  // b - a
  v4f e2x, e2y, e2z;  // c - a
  v4f size;           // the larger of |b - a|_1, |c - a|_1: the scale of the error bounds
  v4i polygon;
  std::uint32_t triangle[kLanes];  // into WorldTriangles::triangles
};

inline v4f abs4(v4f x) { return reinterpret_cast<v4f>(reinterpret_cast<v4i>(x) & 0x7fffffff); }
inline v4f flip4(v4f x, v4i sign) { return reinterpret_cast<v4f>(reinterpret_cast<v4i>(x) ^ sign); }
inline unsigned bits4(v4i m) { return (m[0] & 1u) | (m[1] & 2u) | (m[2] & 4u) | (m[3] & 8u); }
inline v4f splat(float x) { return v4f{x, x, x, x}; }

// A double as a float, overflowing to infinity (a plain conversion is undefined beyond it).
float to_float(double x) {
  constexpr double kMax = std::numeric_limits<float>::max();
  if (x > kMax) return std::numeric_limits<float>::infinity();
  if (x < -kMax) return -std::numeric_limits<float>::infinity();
  return static_cast<float>(x);
}
// Lanes set in a mask of four (baseline x86-64 has no popcount instruction).
inline unsigned lanes_in(unsigned bits) {
  return (bits & 1u) + (bits >> 1 & 1u) + (bits >> 2 & 1u) + (bits >> 3 & 1u);
}

// Step 2's and step 3's view of one ray, in float: the origin centred, the direction divided
// by its largest component (so t runs in units of the ray's t times `scale`).
struct FloatRay {
  float o[3] = {0, 0, 0};
  float inv[3] = {0, 0, 0};
  float margin[3] = {0, 0, 0};        // widening of a split distance along each axis
  float plane_margin[3] = {0, 0, 0};  // a parallel axis: distance from a plane that is "in" it
  bool parallel[3] = {false, false, false};
  bool positive[3] = {false, false, false};
  bool any_parallel = false;
  // The walk's per axis, splat: inverse direction, widening; and which of a node's planes
  // (WideNode::plane) the ray enters and leaves by.
  v4f vinv[3] = {}, vmargin[3] = {};
  int entry_plane[3] = {0, 1, 2}, exit_plane[3] = {3, 4, 5};
  float t0 = 0, t1 = 0;  // the walk's interval in the scene's box
  double scale = 1.0;
  v4f ox{}, oy{}, oz{}, dx{}, dy{}, dz{};
  float d1 = 0;     // |d|_1
  float sigma = 0;  // bounds the rounding of o - a: |o|_1 plus the largest |a|_1
  v4i exclude{};
};

// What a float pass over a packet says per lane (all ones: yes).
struct LaneVerdict {
  v4i miss, hit;
};

// Step 3. The interval is (t_lo, t_hi) in the float ray's units; an infinite end is never
// crossed. (Möller and Trumbore, "Fast, Minimum Storage Ray/Triangle Intersection", 1997.)
inline LaneVerdict float_test(const Packet& p, const FloatRay& r, float t_lo, float t_hi) {
  const v4f sx = r.ox - p.ax, sy = r.oy - p.ay, sz = r.oz - p.az;
  const v4f px = r.dy * p.e2z - r.dz * p.e2y, py = r.dz * p.e2x - r.dx * p.e2z,
            pz = r.dx * p.e2y - r.dy * p.e2x;
  v4f det = p.e1x * px + p.e1y * py + p.e1z * pz;
  v4f u = sx * px + sy * py + sz * pz;
  const v4f qx = sy * p.e1z - sz * p.e1y, qy = sz * p.e1x - sx * p.e1z,
            qz = sx * p.e1y - sy * p.e1x;
  v4f v = r.dx * qx + r.dy * qy + r.dz * qz;
  v4f tn = p.e2x * qx + p.e2y * qy + p.e2z * qz;
  // Error bounds: u and v are triple products of s, d and an edge (s carries the rounding of
  // o and a: sigma); det of the edges and d; tn of the edges and s.
  const v4f s1 = abs4(sx) + abs4(sy) + abs4(sz) + r.sigma;
  const v4f base = kTestErrorBound * p.size;
  const v4f bd = base * r.d1;
  const v4f e = bd * (s1 + p.size), e_det = bd * p.size, e_t = base * p.size * s1;
  // With det made positive, the triangle is hit when u, v, w >= 0 and tn / det is inside.
  const v4i sign = reinterpret_cast<v4i>(det) & static_cast<std::int32_t>(0x80000000u);
  det = abs4(det), u = flip4(u, sign), v = flip4(v, sign), tn = flip4(tn, sign);
  const v4f w = det - u - v;
  const v4i det_clear = det > e_det;
  const v4f hd = t_hi * det, ld = t_lo * det;
  const v4f abs_tn = abs4(tn);
  const v4f bound_hi = e_t + std::abs(t_hi) * e_det + kCompareErrorBound * (abs_tn + abs4(hd));
  const v4f bound_lo = e_t + std::abs(t_lo) * e_det + kCompareErrorBound * (abs_tn + abs4(ld));
  const v4i outside = (u < -e) | (v < -e) | (w < -e);
  const v4i inside = (u > e) & (v > e) & (w > e);
  const v4i hi_inf = v4i{} - static_cast<std::int32_t>(std::isinf(t_hi) && t_hi > 0);
  const v4i lo_inf = v4i{} - static_cast<std::int32_t>(std::isinf(t_lo) && t_lo < 0);
  const v4i beyond = (tn - hd) > bound_hi;
  const v4i before = (ld - tn) > bound_lo;
  const v4i below_hi = ((hd - tn) > bound_hi) | hi_inf;
  const v4i above_lo = ((tn - ld) > bound_lo) | lo_inf;
  return {det_clear & (outside | beyond | before), det_clear & inside & below_hi & above_lo};
}

class FastBvhCaster final : public WorldRayCaster {
 public:
  explicit FastBvhCaster(WorldTriangles triangles)
      : WorldRayCaster(std::move(triangles)), records_(world_rays_detail::records_of(triangles_)) {
    const std::vector<Aabb> boxes = world_rays_detail::boxes_of(records_);
    WideBvhOptions options;
    options.leaf_size = kLeafSize, options.max_leaf = kMaxLeaf;
    options.traversal_cost = kTraversalCost, options.intersection_cost = kIntersectionCost;
    const WideBvh tree = build_wide_bvh(boxes, options);
    if (tree.nodes.empty()) return;
    assert(tree.depth <= kMaxWideDepth);
    Aabb bounds;
    for (const Aabb& box : boxes) bounds.extend(box);
    centre_ = bounds.centre();
    for (int a = 0; a < 3; ++a) {
      // Rounded outwards, so the float box holds the double one.
      box_lo_[a] = down(bounds.lo[a] - centre_[a]);
      box_hi_[a] = up(bounds.hi[a] - centre_[a]);
      box_magnitude_ = std::max({box_magnitude_, std::abs(box_lo_[a]), std::abs(box_hi_[a])});
    }
    lay_out(tree);
    // Centring in double rounds by up to 2^-53 of the uncentred coordinate; counted here in
    // the magnitudes the float bounds scale with (as 2^-26 of the centre's, in float's units).
    const float centre_share = static_cast<float>(
        (std::abs(centre_.x) + std::abs(centre_.y) + std::abs(centre_.z)) * 0x1p-26);
    box_magnitude_ += centre_share;
    vertex_magnitude_ += 3.0f * centre_share;
  }
  std::string name() const override { return "bvh-fast"; }

  std::optional<WorldHit> closest(const WorldRay& ray, WorldRayCounts& counts) const override {
    ++counts.rays;
    Nearest nearest;
    FloatRay r;
    const Setup setup = prepare(ray, r);
    if (setup == Setup::no_hit) return std::nullopt;
    const RaySpace space(ray.origin, ray.direction);
    if (setup == Setup::in_double) {
      for (const TriangleRecord& t : records_) {
        if (t.polygon == ray.exclude) continue;
        ++counts.triangle_tests;
        TriangleHit h;
        if (intersect_triangle(space, t.a, t.b, t.c, ray.t_min, ray.t_max, h))
          nearest.offer(h, t.polygon, t.index);
      }
    } else {
      const float t_lo = to_float(ray.t_min * r.scale);
      float t_hi = to_float(ray.t_max * r.scale);
      float t_cull = r.t1;  // a box entered after this holds nothing nearer (nor tied)
      std::uint64_t tests = 0;
      counts.nodes_visited += walk_any<true>(
          r,
          [&](std::uint32_t first, std::uint32_t count) {
            for (std::uint32_t k = 0; k < count; k += kLanes) {
              const Packet& p = packets_[first + k / kLanes];
              const unsigned lanes = bits4(lane_mask(count - k) & (p.polygon != r.exclude));
              if (lanes == 0) continue;
              tests += lanes_in(lanes);
              unsigned maybe = lanes & ~bits4(float_test(p, r, t_lo, t_hi).miss);
              for (; maybe != 0; maybe &= maybe - 1) {
                const TriangleRecord& t =
                    lane_records_[(first + k / kLanes) * kLanes + std::countr_zero(maybe)];
                TriangleHit h;
                if (!intersect_triangle(space, t.a, t.b, t.c, ray.t_min, ray.t_max, h)) continue;
                nearest.offer(h, t.polygon, t.index);
                t_hi = to_float(nearest.hit.t * r.scale);
                t_cull = std::min(t_cull, up(nearest.hit.t * r.scale));
              }
            }
            return false;
          },
          [&] { return t_cull; });
      counts.triangle_tests += tests;
    }
    if (!nearest.found) return std::nullopt;
    return world_rays_detail::make_hit(triangles_, ray, nearest);
  }

  bool occluded(const WorldRay& ray, WorldRayCounts& counts) const override {
    ++counts.rays;
    FloatRay r;
    const Setup setup = prepare(ray, r);
    if (setup == Setup::no_hit) return false;
    const RaySpace space(ray.origin, ray.direction);
    TriangleHit h;
    if (setup == Setup::in_double) {
      for (const TriangleRecord& t : records_) {
        if (t.polygon == ray.exclude) continue;
        ++counts.triangle_tests;
        if (intersect_triangle(space, t.a, t.b, t.c, ray.t_min, ray.t_max, h)) return true;
      }
      return false;
    }
    const float t_lo = to_float(ray.t_min * r.scale), t_hi = to_float(ray.t_max * r.scale);
    bool hit = false;
    std::uint64_t tests = 0;
    counts.nodes_visited += walk_any<false>(
        r,
        [&](std::uint32_t first, std::uint32_t count) {
          for (std::uint32_t k = 0; k < count; k += kLanes) {
            const Packet& p = packets_[first + k / kLanes];
            const unsigned lanes = bits4(lane_mask(count - k) & (p.polygon != r.exclude));
            if (lanes == 0) continue;
            const LaneVerdict verdict = float_test(p, r, t_lo, t_hi);
            const unsigned clear = lanes & bits4(verdict.hit);
            if (clear != 0) {  // tested up to the first clear hit, as a one-by-one loop would
              tests += lanes_in(lanes & ((clear & -clear) * 2 - 1));
              return hit = true;
            }
            tests += lanes_in(lanes);
            for (unsigned maybe = lanes & ~bits4(verdict.miss); maybe != 0; maybe &= maybe - 1) {
              const TriangleRecord& t =
                  lane_records_[(first + k / kLanes) * kLanes + std::countr_zero(maybe)];
              if (intersect_triangle(space, t.a, t.b, t.c, ray.t_min, ray.t_max, h))
                return hit = true;
            }
          }
          return false;
        },
        [&] { return r.t1; });
    counts.triangle_tests += tests;
    return hit;
  }

 private:
  enum class Setup { no_hit, in_float, in_double };

  static v4i lane_mask(std::uint32_t remaining) {
    const auto n = static_cast<std::int32_t>(std::min(remaining, kLanes));
    return v4i{0, 1, 2, 3} < n;
  }

  // A double rounded to a float below it and above it.
  static float down(double x) {
    const float f = static_cast<float>(x);
    return static_cast<double>(f) > x ? std::nextafter(f, -std::numeric_limits<float>::infinity())
                                      : f;
  }
  static float up(double x) {
    const float f = static_cast<float>(x);
    return static_cast<double>(f) < x ? std::nextafter(f, std::numeric_limits<float>::infinity())
                                      : f;
  }

  // Step 1: the tree's nodes and leaves in the compact layout.
  void lay_out(const WideBvh& tree) {
    nodes_.resize(tree.nodes.size());
    for (std::size_t k = 0; k < tree.nodes.size(); ++k) {
      WideNode& f = nodes_[k];
      for (int c = 0; c < 4; ++c) {
        const WideBvh::Child& child = tree.nodes[k].child[c];
        if (child.empty) {
          for (int a = 0; a < 3; ++a) f.plane[a][c] = 0.0f, f.plane[3 + a][c] = 0.0f;
          f.child[c] = kNoChild;
          continue;
        }
        for (int a = 0; a < 3; ++a) {
          f.plane[a][c] = down(child.box.lo[a] - centre_[a]);
          f.plane[3 + a][c] = up(child.box.hi[a] - centre_[a]);
        }
        if (child.count == 0) {
          assert(child.node < kLeafBit);
          f.child[c] = static_cast<std::int32_t>(child.node);
          continue;
        }
        assert(child.count < 16 && packets_.size() < (1u << 27));
        f.child[c] = static_cast<std::int32_t>(
            kLeafBit | static_cast<std::uint32_t>(packets_.size()) << 4 | child.count);
        for (std::uint32_t i = 0; i < child.count; i += kLanes) {
          Packet p{};
          for (std::uint32_t lane = 0; lane < kLanes && i + lane < child.count; ++lane) {
            const TriangleRecord& t = records_[tree.order[child.first + i + lane]];
            const glm::dvec3 a = t.a - centre_, e1 = t.b - t.a, e2 = t.c - t.a;
            p.ax[lane] = static_cast<float>(a.x), p.ay[lane] = static_cast<float>(a.y),
            p.az[lane] = static_cast<float>(a.z);
            p.e1x[lane] = static_cast<float>(e1.x), p.e1y[lane] = static_cast<float>(e1.y),
            p.e1z[lane] = static_cast<float>(e1.z);
            p.e2x[lane] = static_cast<float>(e2.x), p.e2y[lane] = static_cast<float>(e2.y),
            p.e2z[lane] = static_cast<float>(e2.z);
            const float l1 = std::abs(p.e1x[lane]) + std::abs(p.e1y[lane]) + std::abs(p.e1z[lane]);
            const float l2 = std::abs(p.e2x[lane]) + std::abs(p.e2y[lane]) + std::abs(p.e2z[lane]);
            p.size[lane] = std::max(l1, l2);
            p.polygon[lane] = static_cast<std::int32_t>(t.polygon);
            p.triangle[lane] = t.index;
            vertex_magnitude_ =
                std::max(vertex_magnitude_,
                         std::abs(p.ax[lane]) + std::abs(p.ay[lane]) + std::abs(p.az[lane]));
          }
          packets_.push_back(p);
          for (std::uint32_t lane = 0; lane < kLanes; ++lane) {
            lane_records_.push_back(i + lane < child.count
                                        ? records_[tree.order[child.first + i + lane]]
                                        : TriangleRecord{});
          }
        }
      }
    }
  }

  // The ray in float (step 2's and 3's constants), clipped to the scene's box; in_double when
  // it cannot be (a zero or non-finite direction or origin, or coordinates beyond float's
  // range): then every triangle is tested in double, as brute force does. The bounds carry
  // threefold headroom, so the rounding of the bounds themselves needs no care.
  Setup prepare(const WorldRay& ray, FloatRay& r) const {
    if (!(ray.t_min < ray.t_max) || nodes_.empty()) return Setup::no_hit;
    const glm::dvec3 m = glm::abs(ray.direction);
    const double largest = std::max({m.x, m.y, m.z});
    const bool finite = std::isfinite(largest) && std::isfinite(ray.origin.x) &&
                        std::isfinite(ray.origin.y) && std::isfinite(ray.origin.z);
    if (!finite || !(largest > 0.0)) return Setup::in_double;
    r.scale = largest;  // o + t d = o + (t largest) (d / largest)
    const double inv_largest = 1.0 / largest;
    if (!std::isfinite(inv_largest)) return Setup::in_double;
    const glm::dvec3 oc = ray.origin - centre_;
    const int dominant = m.x == largest ? 0 : (m.y == largest ? 1 : 2);
    // Inside the box the dominant coordinate moves by exactly t (its component is 1), so this
    // bounds |t| wherever the walk looks.
    const float reach = to_float(std::abs(oc[dominant]) + static_cast<double>(box_magnitude_));
    if (!std::isfinite(reach)) return Setup::in_double;
    const float t_margin = kWalkErrorBound * reach;
    float t0 = to_float(ray.t_min * largest), t1 = to_float(ray.t_max * largest);
    for (int a = 0; a < 3; ++a) {
      r.o[a] = to_float(oc[a]);
      if (!std::isfinite(r.o[a])) return Setup::in_double;
    }
    float d[3];
    for (int a = 0; a < 3; ++a) {
      const double dn = ray.direction[a] * inv_largest;
      r.parallel[a] = std::abs(dn) < kParallel;
      d[a] = r.parallel[a] ? 0.0f : static_cast<float>(dn);
      r.positive[a] = dn > 0.0;
      const float reach_a = kWalkErrorBound * (box_magnitude_ + std::abs(r.o[a]));
      // The root: the slab of the scene's box along this axis, widened as a split is.
      if (r.parallel[a]) {
        r.plane_margin[a] = reach_a + static_cast<float>(kParallel) * reach;
        r.any_parallel = true;
        if (r.o[a] < box_lo_[a] - r.plane_margin[a] || r.o[a] > box_hi_[a] + r.plane_margin[a])
          return Setup::no_hit;
        continue;
      }
      r.inv[a] = 1.0f / d[a];
      r.margin[a] = reach_a * std::abs(r.inv[a]) + t_margin;
      float near = (box_lo_[a] - r.o[a]) * r.inv[a], far = (box_hi_[a] - r.o[a]) * r.inv[a];
      if (near > far) std::swap(near, far);
      t0 = std::max(t0, near - r.margin[a]);
      t1 = std::min(t1, far + r.margin[a]);
    }
    if (!(t0 <= t1)) return Setup::no_hit;
    r.t0 = t0, r.t1 = t1;
    r.ox = splat(r.o[0]), r.oy = splat(r.o[1]), r.oz = splat(r.o[2]);
    for (int a = 0; a < 3; ++a) {
      r.vinv[a] = splat(r.inv[a]), r.vmargin[a] = splat(r.margin[a]);
      r.entry_plane[a] = r.positive[a] ? a : a + 3, r.exit_plane[a] = r.positive[a] ? a + 3 : a;
    }
    r.dx = splat(d[0]), r.dy = splat(d[1]), r.dz = splat(d[2]);
    r.d1 = std::abs(d[0]) + std::abs(d[1]) + std::abs(d[2]);
    r.sigma = std::abs(r.o[0]) + std::abs(r.o[1]) + std::abs(r.o[2]) + vertex_magnitude_;
    const auto exclude = static_cast<std::int32_t>(ray.exclude);
    r.exclude = v4i{exclude, exclude, exclude, exclude};
    return Setup::in_float;
  }

  // Step 2: the leaves the ray passes through, nearer boxes first; leaf(first packet, count)
  // returns true to stop; bound() is the interval's current end (a box entered after it is
  // skipped). Parallel: whether the ray has an axis walked as parallel.
  template <bool Ordered, bool Parallel, typename Leaf, typename Bound>
  std::uint32_t walk(const FloatRay& r, Leaf&& leaf, Bound&& bound) const {
    struct Pending {
      std::int32_t code;
      float near;
    };
    Pending stack[3 * kMaxWideDepth + 1];
    int top = 0;
    std::int32_t code = 0;
    std::uint32_t visited = 0;
    const v4f t0 = splat(r.t0);
    const v4f o[3] = {r.ox, r.oy, r.oz};
    for (;;) {
      if (code >= 0) {
        ++visited;
        const WideNode& n = nodes_[static_cast<std::uint32_t>(code)];
        v4f near = t0, far = splat(bound());
        v4i inside = n.child != kNoChild;
        for (int a = 0; a < 3; ++a) {
          if (Parallel && r.parallel[a]) {
            inside &= (n.plane[a] - r.plane_margin[a] <= r.o[a]) &
                      (n.plane[3 + a] + r.plane_margin[a] >= r.o[a]);
            continue;
          }
          const v4f entry = (n.plane[r.entry_plane[a]] - o[a]) * r.vinv[a] - r.vmargin[a];
          const v4f exit = (n.plane[r.exit_plane[a]] - o[a]) * r.vinv[a] + r.vmargin[a];
          near = near > entry ? near : entry;
          far = far < exit ? far : exit;
        }
        unsigned hit = bits4(inside & (near <= far));
        if (hit == 0) goto pop;
        // The nearest child next, the others pending, farthest deepest (closest hit; occlusion
        // takes them in any order).
        Pending found[4];
        int count = 0;
        for (; hit != 0; hit &= hit - 1) {
          const int c = std::countr_zero(hit);
          Pending p{n.child[c], near[c]};
          prefetch(p.code);  // every child hit at once: their cache misses overlap
          int k = count++;
          if (Ordered) {  // farthest first, so the nearest is taken next and the next nearest
                          // popped
            for (; k > 0 && found[k - 1].near < p.near; --k) found[k] = found[k - 1];
          }
          found[k] = p;
        }
        for (int k = 0; k < count - 1; ++k) stack[top++] = found[k];
        code = found[count - 1].code;
        continue;
      }
      {
        const auto leaf_code = static_cast<std::uint32_t>(code);
        if (leaf(leaf_code >> 4 & 0x7ffffffu, leaf_code & 15u)) return visited;
      }
    pop:
      for (;;) {
        if (top == 0) return visited;
        const Pending& p = stack[--top];
        if (p.near > bound()) continue;
        code = p.code;
        break;
      }
    }
  }

  // The first cache lines of a child's node or of its leaf's first packet.
  void prefetch(std::int32_t code) const {
    const char* at;
    if (code >= 0) {
      at = reinterpret_cast<const char*>(&nodes_[static_cast<std::uint32_t>(code)]);
    } else {
      at = reinterpret_cast<const char*>(
          &packets_[static_cast<std::uint32_t>(code) >> 4 & 0x7ffffffu]);
      __builtin_prefetch(at + 128);
    }
    __builtin_prefetch(at);
    __builtin_prefetch(at + 64);
  }

  template <bool Ordered, typename Leaf, typename Bound>
  std::uint32_t walk_any(const FloatRay& r, Leaf&& leaf, Bound&& bound) const {
    return r.any_parallel ? walk<Ordered, true>(r, leaf, bound)
                          : walk<Ordered, false>(r, leaf, bound);
  }

  std::vector<TriangleRecord> records_;       // by triangle: the double test's input
  std::vector<TriangleRecord> lane_records_;  // the same by packet lane, a leaf's in one run
  std::vector<WideNode> nodes_;
  std::vector<Packet> packets_;
  glm::dvec3 centre_{0.0};
  float box_lo_[3] = {0, 0, 0}, box_hi_[3] = {0, 0, 0};  // the scene's box, centred
  float box_magnitude_ = 0.0f;     // the largest |coordinate| of the box (so of a split), centred
  float vertex_magnitude_ = 0.0f;  // the largest |a|_1 of a packet (centred)
};

}  // namespace

std::unique_ptr<WorldRayCaster> make_fast_bvh_caster(const Scene& scene) {
  return std::make_unique<FastBvhCaster>(world_triangles(scene));
}

}  // namespace cgw
