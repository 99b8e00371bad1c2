// Twice the signed area of a 2D polygon (the shoelace formula): positive when its vertices turn
// counter-clockwise in a y-up frame (clockwise on a y-down screen). One formula for window
// points on the fixed grid (exact, in int64) and for points in double.
#pragma once

#include <vector>

namespace cgw {

template <class Point>
auto twice_signed_area(const std::vector<Point>& p) {
  decltype(p[0].x * p[0].y) a = 0;
  for (std::size_t k = 0; k < p.size(); ++k) {
    const Point& u = p[k];
    const Point& v = p[(k + 1) % p.size()];
    a += u.x * v.y - v.x * u.y;
  }
  return a;
}

}  // namespace cgw
