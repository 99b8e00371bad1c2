// Shadow detail polygons (Atherton, Weiler and Greenberg 1978), the notes' object-space method.
// For each light and each receiving polygon P:
//   1. every other polygon Q is cut to the part of it that can stand between P and the light:
//      on the light's side of P's plane and, for a point light, nearer that plane than the
//      light itself (a part beyond the light never meets a ray from P to it);
//   2. that part is cast onto P's plane from the light (a central projection for a point light,
//      a parallel one for a directional light): a shadow polygon on P;
//   3. P is cut by its shadow polygons into convex pieces, each lit or in one shadow
//      (shadow/detail_pieces.h): the lit pieces are the notes' detail polygons, the parts of P
//      the light reaches, attached to P as surface detail;
//   4. a point of P takes the state of the piece it lies in (a point on P's rim, in no piece
//      through rounding, is in shadow when it lies inside one of the shadow polygons).
// Exact for polygon scenes: it agrees with shadow-rays but at points on a shadow's edge. The
// work grows with the square of the polygon count (pairs, bounded first by their boxes), and the
// pieces with the shadows on P, so both have a limit.
#include <algorithm>
#include <cmath>

#include "accel/aabb.h"
#include "shadow/detail_pieces.h"
#include "shadow/shadow_method.h"
#include "visibility/visibility_algorithm.h"

namespace cgw {

namespace {
struct Plane {
  glm::dvec3 normal{0.0};
  double offset = 0.0;
  double distance(const glm::dvec3& p) const { return glm::dot(normal, p) - offset; }
};

Plane plane_of(const Polygon& p) {
  glm::dvec3 n(0.0);
  const std::size_t m = p.vertices.size();
  for (std::size_t i = 0; i < m; ++i) {  // Newell's normal: robust for any planar polygon
    const glm::dvec3& a = p.vertices[i];
    const glm::dvec3& b = p.vertices[(i + 1) % m];
    n +=
        glm::dvec3((a.y - b.y) * (a.z + b.z), (a.z - b.z) * (a.x + b.x), (a.x - b.x) * (a.y + b.y));
  }
  const double length = glm::length(n);
  n = length > 0 ? n / length : glm::dvec3(0, 0, 1);
  return {n, glm::dot(n, p.vertices[0])};
}

// The part of `v` where lo <= distance <= hi (Sutherland-Hodgman against two parallel planes).
std::vector<glm::dvec3> clip_slab(const std::vector<glm::dvec3>& v, const Plane& plane, double lo,
                                  double hi) {
  auto clip = [&](const std::vector<glm::dvec3>& in, double bound, double sign) {
    std::vector<glm::dvec3> out;
    for (std::size_t i = 0; i < in.size(); ++i) {
      const glm::dvec3& a = in[i];
      const glm::dvec3& b = in[(i + 1) % in.size()];
      const double da = sign * (plane.distance(a) - bound), db = sign * (plane.distance(b) - bound);
      if (da >= 0) out.push_back(a);
      if ((da >= 0) != (db >= 0)) out.push_back(a + (b - a) * (da / (da - db)));
    }
    return out;
  };
  std::vector<glm::dvec3> out = clip(v, lo, 1.0);
  if (out.size() >= 3 && std::isfinite(hi)) out = clip(out, hi, -1.0);
  return out.size() >= 3 ? out : std::vector<glm::dvec3>{};
}

// P's plane in 2D: the two coordinates that are not its normal's largest.
struct Flatten {
  int u = 0, v = 1;
  explicit Flatten(const glm::dvec3& n) {
    const glm::dvec3 a = glm::abs(n);
    const int drop = a.x >= a.y && a.x >= a.z ? 0 : (a.y >= a.z ? 1 : 2);
    u = drop == 0 ? 1 : 0;
    v = drop == 2 ? 1 : 2;
  }
  glm::dvec2 operator()(const glm::dvec3& p) const { return {p[u], p[v]}; }
};

struct ShadowPolygon {
  PolygonId caster = kBackgroundId;
  std::vector<glm::dvec2> outline;
  glm::dvec2 lo{0.0}, hi{0.0};
};

// Even-odd crossing test (the polygons are simple: projections of simple polygons).
bool inside(const ShadowPolygon& s, const glm::dvec2& p) {
  if (p.x < s.lo.x || p.x > s.hi.x || p.y < s.lo.y || p.y > s.hi.y) return false;
  bool in = false;
  const std::size_t n = s.outline.size();
  for (std::size_t i = 0, j = n - 1; i < n; j = i++) {
    const glm::dvec2& a = s.outline[i];
    const glm::dvec2& b = s.outline[j];
    if ((a.y > p.y) != (b.y > p.y) && p.x < (b.x - a.x) * (p.y - a.y) / (b.y - a.y) + a.x) in = !in;
  }
  return in;
}

class PreparedDetail final : public PreparedShadows {
 public:
  PreparedDetail(const Scene& scene, const Lighting& lighting, std::size_t limit,
                 std::size_t max_pieces) {
    if (scene.polygons.size() > limit) {
      throw AlgorithmError("shadow-polygons: " + std::to_string(scene.polygons.size()) +
                           " polygons is more than its limit of " + std::to_string(limit) +
                           " (max-polygons); the work grows with the square of the count");
    }
    const std::size_t n = scene.polygons.size();
    std::vector<Plane> planes(n);
    std::vector<Aabb> boxes(n);
    for (std::size_t i = 0; i < n; ++i) {
      planes[i] = plane_of(scene.polygons[i]);
      for (const glm::dvec3& v : scene.polygons[i].vertices) boxes[i].extend(v);
    }
    flatten_.reserve(n);
    for (const Plane& p : planes) flatten_.emplace_back(p.normal);
    for (const Light& light : lighting.lights) {
      std::vector<std::vector<ShadowPolygon>> on(n + 1);
      std::vector<std::vector<DetailPiece>> pieces(n + 1);
      for (std::size_t r = 0; r < n; ++r) {
        cast_onto(scene, planes, boxes, light, r, on[r + 1]);
        pieces[r + 1] = split(scene.polygons[r], flatten_[r], on[r + 1], max_pieces);
      }
      shadows_.push_back(std::move(on));
      pieces_.push_back(std::move(pieces));
    }
  }

  // The pieces of polygon `id` for light `light` (for tests and views).
  const std::vector<DetailPiece>& pieces(std::size_t light, PolygonId id) const {
    return pieces_[light][id];
  }

  ShadowAnswer query(std::size_t light, const ShadowSample& s,
                     ShadowCounts& counts) const override {
    if (s.polygon == kBackgroundId || s.polygon > flatten_.size()) return {};
    const glm::dvec2 p = flatten_[s.polygon - 1](s.position);
    for (const DetailPiece& piece : pieces_[light][s.polygon]) {
      ++counts.polygon_tests;
      if (piece.contains(p)) {
        return piece.shadowed_by == kBackgroundId ? ShadowAnswer{}
                                                  : ShadowAnswer{0.0, piece.shadowed_by};
      }
    }
    for (const ShadowPolygon& shadow : shadows_[light][s.polygon]) {
      ++counts.polygon_tests;
      if (inside(shadow, p)) return {0.0, shadow.caster};
    }
    return {};
  }

 private:
  void cast_onto(const Scene& scene, const std::vector<Plane>& planes,
                 const std::vector<Aabb>& boxes, const Light& light, std::size_t r,
                 std::vector<ShadowPolygon>& out) {
    Plane plane = planes[r];
    const bool directional = light.kind == LightKind::directional;
    const glm::dvec3 u = directional ? glm::normalize(light.direction) : glm::dvec3(0.0);
    // Orient the plane towards the light; a receiver edge-on to it gets no light to shadow.
    double light_side = directional ? -glm::dot(plane.normal, u) : plane.distance(light.position);
    if (light_side == 0.0) return;
    if (light_side < 0.0) {
      plane = {-plane.normal, -plane.offset};
      light_side = -light_side;
    }
    const double scale = std::max(1.0, glm::length(boxes[r].extent()));
    const double touching = 1e-12 * scale;
    const Flatten flat = flatten_[r];
    for (std::size_t q = 0; q < planes.size(); ++q) {
      if (q == r) continue;
      ++build.pairs_tested;
      // 1. The part of Q between P's plane and the light.
      const double hi =
          directional ? std::numeric_limits<double>::infinity() : light_side * (1.0 - 1e-9);
      const std::vector<glm::dvec3> part = clip_slab(scene.polygons[q].vertices, plane, 0.0, hi);
      if (part.empty()) continue;
      double far = 0.0;
      for (const glm::dvec3& v : part) far = std::max(far, plane.distance(v));
      if (far <= touching) continue;  // lies in P's plane: blocks no ray leaving it
      // 2. Cast onto P's plane.
      ShadowPolygon s;
      s.caster = scene.polygons[q].id;
      s.lo = glm::dvec2(std::numeric_limits<double>::infinity());
      s.hi = -s.lo;
      for (const glm::dvec3& v : part) {
        const double d = plane.distance(v);
        const glm::dvec3 cast =
            directional ? v + u * (d / light_side)
                        : light.position + (v - light.position) * (light_side / (light_side - d));
        const glm::dvec2 p = flat(cast);
        s.outline.push_back(p);
        s.lo = glm::min(s.lo, p);
        s.hi = glm::max(s.hi, p);
      }
      const glm::dvec2 rlo = flat(boxes[r].lo), rhi = flat(boxes[r].hi);
      if (s.hi.x < rlo.x || s.lo.x > rhi.x || s.hi.y < rlo.y || s.lo.y > rhi.y)
        continue;  // misses P
      out.push_back(std::move(s));
      ++build.detail_polygons;
    }
  }

  std::vector<DetailPiece> split(const Polygon& receiver, const Flatten& flat,
                                 const std::vector<ShadowPolygon>& shadows,
                                 std::size_t max_pieces) {
    if (shadows.empty()) return {};  // wholly lit: no piece needed, nothing is in shadow
    std::vector<glm::dvec2> outline;
    for (const glm::dvec3& v : receiver.vertices) outline.push_back(flat(v));
    std::vector<std::pair<PolygonId, std::vector<glm::dvec2>>> cast;
    for (const ShadowPolygon& s : shadows) cast.emplace_back(s.caster, s.outline);
    std::vector<DetailPiece> pieces = split_into_detail_pieces(outline, cast, max_pieces);
    for (const DetailPiece& piece : pieces) {
      ++(piece.shadowed_by == kBackgroundId ? build.lit_pieces : build.shadowed_pieces);
    }
    return pieces;
  }

  std::vector<Flatten> flatten_;
  std::vector<std::vector<std::vector<ShadowPolygon>>> shadows_;  // [light][receiver id]
  std::vector<std::vector<std::vector<DetailPiece>>> pieces_;     // [light][receiver id]
};

class ShadowPolygons final : public ShadowMethod {
 public:
  ShadowPolygons(std::size_t limit, std::size_t max_pieces)
      : limit_(limit), max_pieces_(max_pieces) {}
  std::unique_ptr<PreparedShadows> prepare(const Scene& scene, const ScreenScene&,
                                           const Lighting& lighting) const override {
    return std::make_unique<PreparedDetail>(scene, lighting, limit_, max_pieces_);
  }

 private:
  std::size_t limit_, max_pieces_;
};
}  // namespace

ShadowInfo shadow_polygons_info() {
  ShadowInfo info;
  info.name = "shadow-polygons";
  info.summary =
      "shadow detail polygons: each polygon cut, in object space, into the pieces the light "
      "reaches and the pieces the others' shadows cover";
  info.options = {{"max-polygons",
                   "refuse scenes with more polygons than this (the pairs grow as its square)",
                   "4000",
                   {}},
                  {"max-pieces",
                   "refuse a receiver cut into more detail pieces than this (1..1000000)",
                   "100000",
                   {}}};
  info.create = [](const OptionValues& o) {
    return std::make_unique<ShadowPolygons>(
        std::size_t(whole_number_option("shadow-polygons", o, "max-polygons", 1, 100000)),
        std::size_t(whole_number_option("shadow-polygons", o, "max-pieces", 1, 1000000)));
  };
  return info;
}

}  // namespace cgw
