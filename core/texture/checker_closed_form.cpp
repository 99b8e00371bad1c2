#include "texture/checker_closed_form.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <limits>
#include <vector>

#include "common/cancel.h"

namespace cgw {
namespace {

using Polygon2 = std::vector<glm::dvec2>;

double eval(const glm::dvec3& affine, const glm::dvec2& p) {
  return affine.x * p.x + affine.y * p.y + affine.z;
}

// Sutherland-Hodgman against the half-plane h(x, y) >= 0 (h affine): exact but for the rounding
// of the crossing points.
Polygon2 clip(const Polygon2& in, const glm::dvec3& h) {
  Polygon2 out;
  for (std::size_t k = 0; k < in.size(); ++k) {
    const glm::dvec2& a = in[k];
    const glm::dvec2& b = in[(k + 1) % in.size()];
    const double ha = eval(h, a), hb = eval(h, b);
    if (ha >= 0) out.push_back(a);
    if ((ha >= 0) != (hb >= 0)) out.push_back(a + (b - a) * (ha / (ha - hb)));
  }
  return out;
}

double area(const Polygon2& p) {
  double twice = 0;
  for (std::size_t k = 0; k < p.size(); ++k) {
    const glm::dvec2& a = p[k];
    const glm::dvec2& b = p[(k + 1) % p.size()];
    twice += a.x * b.y - a.y * b.x;
  }
  return std::abs(twice) / 2;
}

// Square edges along one texture axis, in texels: square c of a period covers texels
// [first(c), first(c + 1)), first(c) = ceil(c size / cells), the texels the procedural checker
// gives square c (procedural.cpp: square = floor(i cells / size)).
struct Axis {
  int size = 1, cells = 1;
  double first(int c) const { return std::ceil(static_cast<double>(c) * size / cells); }
  // Edge n counting over all periods: n = p cells + c.
  double edge(long long n) const {
    const long long p = n >= 0 ? n / cells : -((-n + cells - 1) / cells);
    return static_cast<double>(p) * size + first(static_cast<int>(n - p * cells));
  }
  int square_of(long long n) const { return static_cast<int>(((n % cells) + cells) % cells); }
  // The edge index whose square holds texel coordinate x.
  long long square_index(double x) const {
    const double period = std::floor(x / size);
    const double in = x - period * size;
    int c = static_cast<int>(std::floor(in * cells / size));
    c = std::clamp(c, 0, cells - 1);
    while (c > 0 && first(c) > in) --c;  // first() rounds up: step back where it overshoots
    while (c + 1 < cells && first(c + 1) <= in) ++c;
    return static_cast<long long>(period) * cells + c;
  }
};

// The half-plane where texel coordinate X / W >= e (sign +1) or <= e (sign -1), W > 0.
glm::dvec3 edge_half_plane(const glm::dvec3& x, const glm::dvec3& w, double e, double sign) {
  return sign * (x - e * w);
}

}  // namespace

bool has_checker_closed_form(const TextureDesc& desc) {
  return desc.procedural == ProceduralKind::checker && desc.sampling.wrap_s == WrapMode::repeat &&
         desc.sampling.wrap_t == WrapMode::repeat;
}

std::optional<CheckerAverage> checker_pixel_average(const TextureDesc& desc,
                                                    const ProjectiveUv& map, int i, int j,
                                                    std::size_t max_squares, double* needed) {
  const double x0 = i, y0 = j;
  const Polygon2 square = {{x0, y0}, {x0 + 1, y0}, {x0 + 1, y0 + 1}, {x0, y0 + 1}};
  // The footprint must be bounded: the whole pixel in front of the plane.
  for (const glm::dvec2& c : square) {
    if (!(eval(map.front, c) > 0) || !(eval(map.w, c) > 0)) return std::nullopt;
  }
  const Axis s{desc.width, desc.cells}, t{desc.height, desc.cells};
  const glm::dvec3 sx = map.u * static_cast<double>(desc.width),
                   tx = map.v * static_cast<double>(desc.height);
  // A projective map keeps the pixel's image convex: its corners bound the squares it reaches.
  double s_lo = std::numeric_limits<double>::infinity(), s_hi = -s_lo, t_lo = s_lo, t_hi = -s_lo;
  for (const glm::dvec2& c : square) {
    const double w = eval(map.w, c), sc = eval(sx, c) / w, tc = eval(tx, c) / w;
    s_lo = std::min(s_lo, sc), s_hi = std::max(s_hi, sc), t_lo = std::min(t_lo, tc),
    t_hi = std::max(t_hi, tc);
  }
  constexpr double kIndexLimit = 1e15;  // beyond this the texel coordinates have lost their phase
  if (!(std::abs(s_lo) < kIndexLimit && std::abs(s_hi) < kIndexLimit &&
        std::abs(t_lo) < kIndexLimit && std::abs(t_hi) < kIndexLimit)) {
    return std::nullopt;
  }
  const long long n0 = s.square_index(s_lo), n1 = s.square_index(s_hi);
  const long long m0 = t.square_index(t_lo), m1 = t.square_index(t_hi);
  const double count = static_cast<double>(n1 - n0 + 1) * static_cast<double>(m1 - m0 + 1);
  if (count > static_cast<double>(std::min(max_squares, kMaxClosedFormSquares))) {
    if (needed != nullptr) *needed = count;
    return std::nullopt;
  }

  const double total = area(square);
  double on_a = 0;
  CheckerAverage out;
  for (long long n = n0; n <= n1; ++n) {
    // One column of squares, then each square of it with color_a (even square sum).
    Polygon2 column = clip(square, edge_half_plane(sx, map.w, s.edge(n), 1.0));
    column = clip(column, edge_half_plane(sx, map.w, s.edge(n + 1), -1.0));
    if (column.size() < 3) continue;
    for (long long m = m0; m <= m1; ++m) {
      if ((s.square_of(n) + t.square_of(m)) % 2 != 0) continue;
      Polygon2 cell = clip(column, edge_half_plane(tx, map.w, t.edge(m), 1.0));
      cell = clip(cell, edge_half_plane(tx, map.w, t.edge(m + 1), -1.0));
      ++out.squares;
      if (cell.size() >= 3) on_a += area(cell);
    }
  }
  const float share = static_cast<float>(std::clamp(on_a / total, 0.0, 1.0));
  out.color = desc.color_b + (desc.color_a - desc.color_b) * share;
  return out;
}

TexturedFrame checker_closed_form_truth(const Scene& scene, const ScreenScene& screen,
                                        const VisibilityFrame& visible, std::size_t square_budget) {
  TexturedFrame f = blank_textured_frame(scene, visible);
  const auto t_start = std::chrono::steady_clock::now();
  std::vector<std::optional<ProjectiveUv>> maps(scene.polygons.size() + 1);
  for (const ScreenPolygon& sp : screen.polygons) {
    const Polygon& p = scene.polygons[sp.id - 1];
    if (p.texture < 0 || p.uvs.empty() ||
        !has_checker_closed_form(scene.textures[static_cast<std::size_t>(p.texture)])) {
      continue;
    }
    maps[sp.id] = SurfaceMapping(screen.view, p, sp).projective_uv();
  }
  std::uint64_t samples = 0, squares = 0, over_budget = 0;
  for (int j = 0; j < f.height; ++j) {
    throw_if_cancelled();
    for (int i = 0; i < f.width; ++i) {
      const std::size_t k = f.index(i, j);
      const PolygonId id = visible.ids[k];
      if (id == kBackgroundId || !maps[id]) continue;
      const Polygon& p = scene.polygons[id - 1];
      const std::size_t left = square_budget - std::min<std::size_t>(squares, square_budget);
      const TextureDesc& desc = scene.textures[static_cast<std::size_t>(p.texture)];
      double needed = 0.0;
      const auto average = checker_pixel_average(desc, *maps[id], i, j, left, &needed);
      if (!average) {
        // Within the per-pixel limit but past what the frame has left: counted, not silent.
        if (needed > 0.0 && needed <= static_cast<double>(kMaxClosedFormSquares)) ++over_budget;
        continue;
      }
      f.color[k] = combine(p.texture_combine, p.color, glm::vec4(average->color, 1.0f));
      f.textured[k] = 1;
      ++samples;
      squares += average->squares;
    }
  }
  f.sample_ms =
      std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t_start).count();
  f.counters.set("texture/samples", static_cast<double>(samples));
  f.counters.set("texture/closed_form_squares", static_cast<double>(squares));
  f.counters.set("texture/closed_form_over_budget_pixels", static_cast<double>(over_budget));
  return f;
}

}  // namespace cgw
