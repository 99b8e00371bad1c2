#include "measure/exact_hit.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <optional>

#include "pipeline/ray_depth.h"

namespace cgw {
namespace {

__extension__ typedef __float128 Quad;  // GCC's binary128; +, -, *, / need no library

// The unit roundoff of binary128, and a generous count of roundings per expression.
const Quad kQuadEpsilon = static_cast<Quad>(std::ldexp(1.0, -112));
constexpr double kRoundings = 16.0;

Quad magnitude(Quad x) { return x < 0 ? -x : x; }

struct QuadVector {
  Quad x, y, z;
};
QuadVector to_quad(const glm::dvec3& v) { return {v.x, v.y, v.z}; }
QuadVector minus(const QuadVector& a, const QuadVector& b) {
  return {a.x - b.x, a.y - b.y, a.z - b.z};
}
QuadVector cross(const QuadVector& a, const QuadVector& b) {
  return {a.y * b.z - a.z * b.y, a.z * b.x - a.x * b.z, a.x * b.y - a.y * b.x};
}
Quad dot(const QuadVector& a, const QuadVector& b) { return a.x * b.x + a.y * b.y + a.z * b.z; }
QuadVector abs(const QuadVector& a) { return {magnitude(a.x), magnitude(a.y), magnitude(a.z)}; }
// The magnitudes of the terms of a x b, summed per component: what its rounding scales with.
QuadVector cross_terms(const QuadVector& a, const QuadVector& b) {
  const QuadVector p = abs(a), q = abs(b);
  return {p.y * q.z + p.z * q.y, p.z * q.x + p.x * q.z, p.x * q.y + p.y * q.x};
}

// A value and a bound on its rounding error.
struct Bounded {
  Quad value = 0, error = 0;
  int sign() const { return value > error ? 1 : (value < -error ? -1 : 0); }  // 0: too close
};
// dot(d, a x b) with its bound: every term's magnitude times the roundings.
Bounded triple(const QuadVector& a, const QuadVector& b, const QuadVector& d) {
  return {dot(d, cross(a, b)), kRoundings * kQuadEpsilon * dot(abs(d), cross_terms(a, b))};
}

enum class Side { inside, outside, unsure };

// Does the ray o + t d pass through the triangle (or convex polygon) v? On an edge's line, or
// too close to one to tell: unsure.
Side through_polygon(const std::vector<glm::dvec3>& v, const QuadVector& o, const QuadVector& d) {
  int sign = 0;
  bool unsure = false;
  for (std::size_t k = 0; k < v.size(); ++k) {
    const QuadVector a = minus(to_quad(v[k]), o), b = minus(to_quad(v[(k + 1) % v.size()]), o);
    const int s = triple(a, b, d).sign();
    if (s == 0) {
      unsure = true;  // the ray meets this edge's line, or too close to tell
      continue;
    }
    if (sign != 0 && s != sign) return Side::outside;
    sign = s;
  }
  return unsure ? Side::unsure : Side::inside;
}

// The ray parameter where it meets the polygon's plane: num / den, exact up to the bound.
struct Depth {
  Quad num = 0, den = 0, num_error = 0, den_error = 0;
};
Depth plane_depth(const std::vector<glm::dvec3>& v, const QuadVector& o, const QuadVector& d) {
  const QuadVector a = to_quad(v[0]), e1 = minus(to_quad(v[1]), a), e2 = minus(to_quad(v[2]), a);
  const QuadVector n = cross(e1, e2), n_abs = cross_terms(e1, e2);
  const QuadVector ao = minus(a, o);
  Depth t;
  t.num = dot(n, ao);
  t.den = dot(n, d);
  t.num_error = kRoundings * kQuadEpsilon * 2 * dot(n_abs, abs(ao));
  t.den_error = kRoundings * kQuadEpsilon * 2 * dot(n_abs, abs(d));
  return t;
}

// Sign of a - b for two depths (positive denominators made so by the caller): 0 when too close.
int compare(const Depth& a, const Depth& b) {
  const Quad lhs = a.num * b.den, rhs = b.num * a.den;
  const Quad error = magnitude(a.num) * b.den_error + a.num_error * magnitude(b.den) +
                     magnitude(b.num) * a.den_error + b.num_error * magnitude(a.den) +
                     kRoundings * kQuadEpsilon * (magnitude(lhs) + magnitude(rhs));
  const Quad diff = lhs - rhs;
  return diff > error ? 1 : (diff < -error ? -1 : 0);
}

constexpr double kInfinity = std::numeric_limits<double>::infinity();

// From the pixel centre to the nearest edge of the polygon's unsnapped window outline, pixels.
double edge_distance(const ScreenPolygon& p, int i, int j) {
  const glm::dvec2 c(i + 0.5, j + 0.5);
  double best = kInfinity;
  for (std::size_t k = 0; k < p.window.size(); ++k) {
    const glm::dvec2 a(p.window[k]), b(p.window[(k + 1) % p.window.size()]);
    const glm::dvec2 e = b - a;
    const double len2 = glm::dot(e, e);
    const double t = len2 > 0.0 ? std::clamp(glm::dot(c - a, e) / len2, 0.0, 1.0) : 0.0;
    best = std::min(best, glm::length(c - (a + t * e)));
  }
  return best;
}

}  // namespace

const char* to_string(ExactVerdict verdict) {
  switch (verdict) {
    case ExactVerdict::first_right:
      return "first right";
    case ExactVerdict::second_right:
      return "second right";
    case ExactVerdict::neither_right:
      return "neither right";
    case ExactVerdict::too_close:
      return "too close to call";
  }
  return "?";
}

std::vector<Judgement> judge_pixels(const ScreenScene& scene,
                                    std::span<const PixelAnswers> pixels) {
  struct State {
    EyeRay ray;
    bool certain = true;
    std::optional<std::size_t> best;
    Depth best_depth;
    bool first_met = false, second_met = false;  // certainly met
  };
  std::vector<State> states(pixels.size());
  std::vector<std::vector<std::size_t>> by_row(
      static_cast<std::size_t>(std::max(scene.height(), 0)));
  for (std::size_t k = 0; k < pixels.size(); ++k) {
    states[k].ray = sample_ray(scene.view, pixels[k].i, pixels[k].j);
    if (pixels[k].j >= 0 && pixels[k].j < scene.height())
      by_row[static_cast<std::size_t>(pixels[k].j)].push_back(k);
  }
  const Quad near = scene.view.camera.near, far = scene.view.camera.far;
  const Depth near_depth{near, 1, 0, 0}, far_depth{far, 1, 0, 0};
  for (std::size_t q = 0; q < scene.polygons.size(); ++q) {
    const ScreenPolygon& p = scene.polygons[q];
    const int j0 = std::max(p.row_begin - 1, 0), j1 = std::min(p.row_end, scene.height() - 1);
    for (int j = j0; j <= j1; ++j) {
      for (std::size_t k : by_row[static_cast<std::size_t>(j)]) {
        const PixelAnswers& px = pixels[k];
        if (px.i < p.col_begin - 1 || px.i > p.col_end) continue;
        State& st = states[k];
        const QuadVector o = to_quad(st.ray.origin), d = to_quad(st.ray.direction);
        // Triangles only: the edge test is the convex one (a polygon of more vertices is unsure).
        const Side side =
            p.eye_vertices.size() == 3 ? through_polygon(p.eye_vertices, o, d) : Side::unsure;
        if (side == Side::outside) continue;
        Depth t = plane_depth(p.eye_vertices, o, d);
        if (t.den < 0) t.num = -t.num, t.den = -t.den;
        const int after_near = compare(t, near_depth), before_far = compare(far_depth, t);
        if (after_near < 0 || before_far < 0) continue;
        if (side == Side::unsure || after_near == 0 || before_far == 0 || !(t.den > t.den_error)) {
          st.certain = false;
          continue;
        }
        st.first_met |= p.id == px.first;
        st.second_met |= p.id == px.second;
        if (!st.best) {
          st.best = q, st.best_depth = t;
          continue;
        }
        const int order = compare(t, st.best_depth);
        if (order == 0) st.certain = false;
        if (order < 0) st.best = q, st.best_depth = t;
      }
    }
  }
  std::vector<const ScreenPolygon*> by_id;  // ids are unique; the scene holds them in id order
  for (const ScreenPolygon& p : scene.polygons) {
    if (p.id >= by_id.size()) by_id.resize(p.id + 1, nullptr);
    by_id[p.id] = &p;
  }
  auto polygon = [&](PolygonId id) { return id < by_id.size() ? by_id[id] : nullptr; };
  std::vector<Judgement> out(pixels.size());
  for (std::size_t k = 0; k < pixels.size(); ++k) {
    const State& st = states[k];
    const PixelAnswers& px = pixels[k];
    Judgement& r = out[k];
    const ScreenPolygon *a = polygon(px.first), *b = polygon(px.second);
    const bool snapped_cover_both = a != nullptr && b != nullptr &&
                                    covers_sample(a->edges, px.i, px.j) &&
                                    covers_sample(b->edges, px.i, px.j);
    r.kind = snapped_cover_both && st.first_met && st.second_met ? Disagreement::depth
                                                                 : Disagreement::coverage;
    r.edge_distance = std::min(a ? edge_distance(*a, px.i, px.j) : kInfinity,
                               b ? edge_distance(*b, px.i, px.j) : kInfinity);
    if (!st.certain) continue;
    r.exact = st.best ? scene.polygons[*st.best].id : kBackgroundId;
    if (st.best)
      r.edge_distance =
          std::min(r.edge_distance, edge_distance(scene.polygons[*st.best], px.i, px.j));
    r.verdict = r.exact == px.first    ? ExactVerdict::first_right
                : r.exact == px.second ? ExactVerdict::second_right
                                       : ExactVerdict::neither_right;
  }
  return out;
}

}  // namespace cgw
