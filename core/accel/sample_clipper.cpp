#include "accel/sample_clipper.h"

#include <algorithm>
#include <cmath>
#include <glm/glm.hpp>
#include <limits>

namespace cgw {
namespace {

// Window depths within this of a cell's depth range count as inside it (the margin the ray
// caster's stop rule also uses; window depth is rounded, its error is far below this).
constexpr double kDepthMargin = 1e-9;
// Rounding of DepthPlane::at() and of clipped vertices: a few operations, each within an ulp
// of the largest term, with room to spare.
constexpr double kDepthRoundings = 64.0;
// Clipped vertices are computed in floating point: their box is widened by this (pixels)
// before it is shrunk to pixel centres, far more than the rounding of a few operations on
// coordinates of at most 2^16 pixels.
constexpr double kClipPad = 1e-6;

// Pixel centres c + 0.5 in [lo, hi], as the column or row range [first, last] inside [0, size).
struct CentreRange {
  int first = 0, last = -1;
  bool empty() const { return first > last; }
};
CentreRange centres_in(double lo, double hi, int size) {
  const double limit = static_cast<double>(size);
  const double first = std::ceil(std::clamp(lo - 0.5, -1.0, limit));
  const double last = std::floor(std::clamp(hi - 0.5, -1.0, limit));
  return {std::max(0, static_cast<int>(first)), std::min(size - 1, static_cast<int>(last))};
}

// The columns [lo, hi] of one row where the plane, linear along the row with slope dz per
// pixel and z_lo at column lo, may lie in [z0, z1]: solved in floating point, then one column
// wider on each side, so rounding never drops a column whose depth is inside.
CentreRange columns_in_depth(int lo, int hi, double z_lo, double dz, double z0, double z1) {
  if (dz == 0.0) return z_lo >= z0 && z_lo <= z1 ? CentreRange{lo, hi} : CentreRange{};
  double a = lo + (z0 - z_lo) / dz, b = lo + (z1 - z_lo) / dz;
  if (a > b) std::swap(a, b);
  a = std::clamp(a, lo - 2.0, hi + 2.0);
  b = std::clamp(b, lo - 2.0, hi + 2.0);
  return {std::max(lo, static_cast<int>(std::floor(a)) - 1),
          std::min(hi, static_cast<int>(std::ceil(b)) + 1)};
}

// Sutherland-Hodgman: the part of a convex polygon where f(p) = dot(n, p) + c >= 0.
void clip_half_plane(const std::vector<glm::dvec2>& in, const glm::dvec2& n, double c,
                     std::vector<glm::dvec2>& out) {
  out.clear();
  for (std::size_t k = 0; k < in.size(); ++k) {
    const glm::dvec2& p = in[k];
    const glm::dvec2& q = in[(k + 1) % in.size()];
    const double fp = glm::dot(n, p) + c, fq = glm::dot(n, q) + c;
    if (fp >= 0.0) out.push_back(p);
    if ((fp >= 0.0) != (fq >= 0.0)) out.push_back(p + (q - p) * (fp / (fp - fq)));
  }
}

}  // namespace

bool convex_on_grid(const std::vector<FixedPoint>& v) {
  // Every turn the same way (zero turns ignored), and x changing direction at most twice,
  // which excludes stars whose turns all agree.
  const std::size_t n = v.size();
  if (n < 3) return false;
  int turn = 0, x_direction_changes = 0, first_dx = 0, last_dx = 0;
  for (std::size_t k = 0; k < n; ++k) {
    const FixedPoint& a = v[k];
    const FixedPoint& b = v[(k + 1) % n];
    const FixedPoint& c = v[(k + 2) % n];
    const std::int64_t cross = (b.x - a.x) * (c.y - b.y) - (b.y - a.y) * (c.x - b.x);
    const int t = (cross > 0) - (cross < 0);
    if (t != 0 && turn != 0 && t != turn) return false;
    if (t != 0) turn = t;
    const int dx = (b.x > a.x) - (b.x < a.x);
    if (dx == 0) continue;
    if (last_dx != 0 && dx != last_dx) ++x_direction_changes;
    if (first_dx == 0) first_dx = dx;
    last_dx = dx;
  }
  if (first_dx != 0 && last_dx != first_dx) ++x_direction_changes;
  return turn != 0 && x_direction_changes <= 2;
}

SampleClipper::SampleClipper(const ScreenScene& scene) : scene_(scene) {}

double SampleClipper::depth_pad(std::uint32_t prim) const {
  const DepthPlane& d = scene_.polygons[prim].depth;
  const double largest = std::abs(d.dzdx) * (scene_.width() + 1.0) +
                         std::abs(d.dzdy) * (scene_.height() + 1.0) + std::abs(d.z0) + 1.0;
  return kDepthMargin + kDepthRoundings * std::numeric_limits<double>::epsilon() * largest;
}

bool SampleClipper::convex(std::uint32_t prim) const {
  return convex_on_grid(scene_.polygons[prim].fixed);
}

Aabb SampleClipper::samples_bounds(std::uint32_t prim) const {
  constexpr double kInf = std::numeric_limits<double>::infinity();
  const Aabb image{{0.0, 0.0, -kInf}, {scene_.width(), scene_.height(), kInf}};
  return clip(prim, image, image);
}

Aabb SampleClipper::clip(std::uint32_t prim, const Aabb& bounds, const Aabb& cell) const {
  const ScreenPolygon& p = scene_.polygons[prim];
  const Aabb within{glm::max(bounds.lo, cell.lo), glm::min(bounds.hi, cell.hi)};
  CentreRange cols = centres_in(within.lo.x, within.hi.x, scene_.width());
  CentreRange rows = centres_in(within.lo.y, within.hi.y, scene_.height());
  cols = {std::max(cols.first, p.col_begin), std::min(cols.last, p.col_end - 1)};
  rows = {std::max(rows.first, p.row_begin), std::min(rows.last, p.row_end - 1)};
  if (cols.empty() || rows.empty()) return {};
  const double pad = depth_pad(prim);
  double z0 = cell.lo.z - pad, z1 = cell.hi.z + pad;
  // Bounds already inside the cell's depth range (the usual case: splits across the screen)
  // need no cut in depth.
  if (bounds.lo.z >= cell.lo.z && bounds.hi.z <= cell.hi.z) {
    z0 = -std::numeric_limits<double>::infinity(), z1 = std::numeric_limits<double>::infinity();
  }
  if (rows.last - rows.first >= kExactClipRows && convex(prim)) {
    return clip_polygon(prim, cols.first, cols.last, rows.first, rows.last, z0, z1);
  }
  return clip_rows(prim, cols.first, cols.last, rows.first, rows.last, z0, z1);
}

Aabb SampleClipper::clip_rows(std::uint32_t prim, int col0, int col1, int row0, int row1, double z0,
                              double z1) const {
  const ScreenPolygon& p = scene_.polygons[prim];
  const bool depth_clipped = std::isfinite(z0) || std::isfinite(z1);
  // Per thread, so that clipping may run on several build threads at once.
  thread_local std::vector<PixelSpan> spans;
  thread_local std::vector<std::int64_t> crossings;
  Aabb out;
  double z_min = std::numeric_limits<double>::infinity(), z_max = -z_min;
  for (int j = row0; j <= row1; ++j) {
    spans.clear();
    covered_spans(p.edges, j, scene_.width(), spans, crossings);
    for (const PixelSpan& s : spans) {
      CentreRange run{std::max(s.begin, col0), std::min(s.end - 1, col1)};
      if (run.empty()) continue;
      if (depth_clipped) {
        run = columns_in_depth(run.first, run.last, p.depth.at_pixel_centre(run.first, j),
                               p.depth.dzdx, z0, z1);
        if (run.empty()) continue;
      }
      const double za = p.depth.at_pixel_centre(run.first, j),
                   zb = p.depth.at_pixel_centre(run.last, j);
      z_min = std::min({z_min, za, zb});
      z_max = std::max({z_max, za, zb});
      out.extend(glm::dvec3(run.first + 0.5, j + 0.5, 0.0));
      out.extend(glm::dvec3(run.last + 0.5, j + 0.5, 0.0));
    }
  }
  if (out.empty()) return out;
  // Between a run's ends the plane is linear: its depths there are within the pad of the ends'.
  const double pad = depth_pad(prim);
  out.lo.z = z_min - pad;
  out.hi.z = z_max + pad;
  return out;
}

Aabb SampleClipper::clip_polygon(std::uint32_t prim, int col0, int col1, int row0, int row1,
                                 double z0, double z1) const {
  const ScreenPolygon& p = scene_.polygons[prim];
  thread_local std::vector<glm::dvec2> polygon, scratch;
  polygon.clear();
  for (const FixedPoint& f : p.fixed) polygon.emplace_back(to_pixels(f.x), to_pixels(f.y));
  // The cell's pixel centres span [col0 + 0.5, col1 + 0.5] x [row0 + 0.5, row1 + 0.5].
  const double x0 = col0 + 0.5 - kClipPad, x1 = col1 + 0.5 + kClipPad;
  const double y0 = row0 + 0.5 - kClipPad, y1 = row1 + 0.5 + kClipPad;
  auto cut = [&](const glm::dvec2& n, double c) {
    clip_half_plane(polygon, n, c, scratch);
    std::swap(polygon, scratch);
    return !polygon.empty();
  };
  const glm::dvec2 slope(p.depth.dzdx, p.depth.dzdy);
  if (!cut({1, 0}, -x0) || !cut({-1, 0}, x1) || !cut({0, 1}, -y0) || !cut({0, -1}, y1)) return {};
  // The depth slab z0 <= z(x, y) <= z1 (z = slope . (x, y) + z0 of the plane), when finite.
  if (std::isfinite(z0) && !cut(slope, p.depth.z0 - z0)) return {};
  if (std::isfinite(z1) && !cut(-slope, z1 - p.depth.z0)) return {};
  glm::dvec2 lo(std::numeric_limits<double>::infinity()),
      hi(-std::numeric_limits<double>::infinity());
  double z_min = std::numeric_limits<double>::infinity(), z_max = -z_min;
  for (const glm::dvec2& v : polygon) {
    lo = glm::min(lo, v), hi = glm::max(hi, v);
    const double z = p.depth.at(v.x, v.y);
    z_min = std::min(z_min, z), z_max = std::max(z_max, z);
  }
  CentreRange cols = centres_in(lo.x - kClipPad, hi.x + kClipPad, scene_.width());
  CentreRange rows = centres_in(lo.y - kClipPad, hi.y + kClipPad, scene_.height());
  cols = {std::max(cols.first, col0), std::min(cols.last, col1)};
  rows = {std::max(rows.first, row0), std::min(rows.last, row1)};
  if (cols.empty() || rows.empty()) return {};
  // One pixel centre left: decided exactly, so that a box of one pixel always holds a
  // covered sample, whichever way it was found.
  if (cols.first == cols.last && rows.first == rows.last &&
      !covers_sample(p.edges, cols.first, rows.first))
    return {};
  // Over the clipped polygon the plane's depths lie between those at its vertices; the depth
  // slab was cut with the pad already, and the pad covers the vertices' rounding.
  const double pad = depth_pad(prim);
  return {{cols.first + 0.5, rows.first + 0.5, z_min - pad},
          {cols.last + 0.5, rows.last + 0.5, z_max + pad}};
}

}  // namespace cgw
