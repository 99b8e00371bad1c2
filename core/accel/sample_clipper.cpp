#include "accel/sample_clipper.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace cgw {
namespace {

// Window depths within this of a cell's depth range count as inside it (the margin the ray
// caster's stop rule also uses; window depth is rounded, its error is far below this).
constexpr double kDepthMargin = 1e-9;
// Rounding of DepthPlane::at(): a few operations, each within an ulp of the largest term.
constexpr double kDepthRoundings = 8.0;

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
  return {std::max(lo, static_cast<int>(std::floor(a)) - 1), std::min(hi, static_cast<int>(std::ceil(b)) + 1)};
}

}  // namespace

SampleClipper::SampleClipper(const ScreenScene& scene) : scene_(scene) {
  depth_pad_.reserve(scene.polygons.size());
  const double w = scene.width() + 1.0, h = scene.height() + 1.0;
  for (const ScreenPolygon& p : scene.polygons) {
    const double largest = std::abs(p.depth.dzdx) * w + std::abs(p.depth.dzdy) * h + std::abs(p.depth.z0) + 1.0;
    depth_pad_.push_back(kDepthMargin + kDepthRoundings * std::numeric_limits<double>::epsilon() * largest);
  }
}

Aabb SampleClipper::samples_bounds(std::uint32_t prim) const {
  constexpr double kInf = std::numeric_limits<double>::infinity();
  const Aabb image{{0.0, 0.0, -kInf}, {scene_.width(), scene_.height(), kInf}};
  return clip(prim, image, image);
}

Aabb SampleClipper::clip(std::uint32_t prim, const Aabb& bounds, const Aabb& cell) const {
  const ScreenPolygon& p = scene_.polygons[prim];
  Aabb out;
  const Aabb within{glm::max(bounds.lo, cell.lo), glm::min(bounds.hi, cell.hi)};
  CentreRange cols = centres_in(within.lo.x, within.hi.x, scene_.width());
  CentreRange rows = centres_in(within.lo.y, within.hi.y, scene_.height());
  cols = {std::max(cols.first, p.col_begin), std::min(cols.last, p.col_end - 1)};
  rows = {std::max(rows.first, p.row_begin), std::min(rows.last, p.row_end - 1)};
  if (cols.empty() || rows.empty()) return out;
  const double pad = depth_pad_[prim];
  const double z0 = cell.lo.z - pad, z1 = cell.hi.z + pad;
  const bool depth_clipped = std::isfinite(z0) || std::isfinite(z1);
  // Per thread, so that clipping may run on several build threads at once.
  thread_local std::vector<PixelSpan> spans;
  thread_local std::vector<std::int64_t> crossings;
  double z_min = std::numeric_limits<double>::infinity(), z_max = -z_min;
  for (int j = rows.first; j <= rows.last; ++j) {
    spans.clear();
    covered_spans(p.edges, j, scene_.width(), spans, crossings);
    for (const PixelSpan& s : spans) {
      CentreRange run{std::max(s.begin, cols.first), std::min(s.end - 1, cols.last)};
      if (run.empty()) continue;
      if (depth_clipped) {
        run = columns_in_depth(run.first, run.last, p.depth.at_pixel_centre(run.first, j), p.depth.dzdx, z0, z1);
        if (run.empty()) continue;
      }
      const double za = p.depth.at_pixel_centre(run.first, j), zb = p.depth.at_pixel_centre(run.last, j);
      z_min = std::min({z_min, za, zb});
      z_max = std::max({z_max, za, zb});
      out.extend(glm::dvec3(run.first + 0.5, j + 0.5, 0.0));
      out.extend(glm::dvec3(run.last + 0.5, j + 0.5, 0.0));
    }
  }
  if (out.empty()) return out;
  // Between a run's ends the plane is linear: its depths there are within the pad of the ends'.
  out.lo.z = z_min - pad;
  out.hi.z = z_max + pad;
  return out;
}

}  // namespace cgw
