#include "visibility/warnock_depth.h"

#include <array>
#include <cmath>
#include <limits>

#include "pipeline/ray_depth.h"

namespace cgw::warnock {
namespace {

constexpr double kUnitRoundoff = std::numeric_limits<double>::epsilon() / 2.0;

// at() adds three products, so its rounding error is a few units of roundoff times
// magnitude() (Higham, Accuracy and Stability of Numerical Algorithms, 2nd ed., sec. 3.1); the
// planes' coefficients and the reference's ray-plane division carry errors of the same order.
// Depths closer than 2^24 units of roundoff times the magnitudes (about 2e-9 of it) are
// treated as a possible tie: far more than all those errors together, and still far below any
// depth difference a scene means to show.
constexpr double kTieUnits = double{1 << 24};
// The window shortcut asks for twice the tie margin at the corners: the gap and the margin are
// both affine over the window (x, y > 0), so every interior sample then keeps a gap above the
// tie margin plus the few units its own evaluation can lose.
constexpr double kShortcutUnits = 2.0 * kTieUnits;

// |dzdx| x + |dzdy| y + |z0|: the size of the terms at() adds up.
double magnitude(const DepthPlane& p, double x, double y) {
  return std::abs(p.dzdx) * x + std::abs(p.dzdy) * y + std::abs(p.z0);
}

double margin(double units, const DepthPlane& a, const DepthPlane& b, double x, double y) {
  return units * kUnitRoundoff * (magnitude(a, x, y) + magnitude(b, x, y));
}

bool same_eye_plane(const ScreenPolygon& a, const ScreenPolygon& b) {
  return a.eye_normal == b.eye_normal && a.eye_offset == b.eye_offset;
}

}  // namespace

bool wins_at_sample(const ScreenScene& scene, const ScreenPolygon& a, double za,
                    const ScreenPolygon& b, double zb, int i, int j,
                    std::uint64_t& reference_decisions) {
  const double x = i + 0.5, y = j + 0.5;
  if (std::abs(za - zb) > margin(kTieUnits, a.depth, b.depth, x, y)) return za < zb;
  ++reference_decisions;
  return ray_depth_wins(a, b, sample_ray(scene.view, i, j));
}

bool in_front_everywhere(const ScreenPolygon& front, const ScreenPolygon& back, const Window& w,
                         std::uint64_t& comparisons) {
  // One eye-space plane gives bit-identical depths everywhere, the reference's included: the
  // id rule decides alone.
  if (same_eye_plane(front, back)) return front.id < back.id;
  const std::array<int, 2> cols{w.x0, w.x1 - 1};
  const std::array<int, 2> rows{w.y0, w.y1 - 1};
  for (int j : rows) {
    for (int i : cols) {
      const double x = i + 0.5, y = j + 0.5;  // as at_pixel_centre() forms them
      ++comparisons;
      const double gap = back.depth.at(x, y) - front.depth.at(x, y);
      // Written so that a NaN gap answers "not in front" (then the window is subdivided).
      if (!(gap > margin(kShortcutUnits, front.depth, back.depth, x, y))) return false;
    }
  }
  return true;
}

}  // namespace cgw::warnock
