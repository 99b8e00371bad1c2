#include "geometry/triangulate.h"

#include <gtest/gtest.h>

#include <cmath>

namespace cgw {
namespace {

double shoelace(const std::vector<glm::dvec3>& v) {
  double a = 0.0;
  for (std::size_t k = 0; k < v.size(); ++k) {
    a += v[k].x * v[(k + 1) % v.size()].y - v[(k + 1) % v.size()].x * v[k].y;
  }
  return 0.5 * a;
}

double triangles_area(const std::vector<glm::dvec3>& v, const std::vector<Triangle>& t) {
  double a = 0.0;
  for (const Triangle& tri : t) a += shoelace({v[tri[0]], v[tri[1]], v[tri[2]]});
  return a;
}

TEST(Triangulate, ConcaveCombGivesNMinusTwoTrianglesWithTheSameSignedArea) {
  const std::vector<glm::dvec3> comb{{0, 0, 0}, {5, 0, 0}, {5, 3, 0}, {4, 3, 0},
                                     {4, 1, 0}, {3, 1, 0}, {3, 3, 0}, {2, 3, 0},
                                     {2, 1, 0}, {1, 1, 0}, {1, 3, 0}, {0, 3, 0}};
  const auto t = triangulate_polygon(comb);
  EXPECT_EQ(t.size(), comb.size() - 2);
  EXPECT_NEAR(triangles_area(comb, t), shoelace(comb), 1e-12);
  for (const Triangle& tri : t) {
    EXPECT_GT(shoelace({comb[tri[0]], comb[tri[1]], comb[tri[2]]}), 0.0) << "keeps the winding";
  }
}

TEST(Triangulate, ClockwiseAndTiltedPolygonsAreHandled) {
  std::vector<glm::dvec3> star;
  for (int k = 0; k < 10; ++k) {
    const double a = -k * 3.14159265358979 / 5, r = k % 2 == 0 ? 2.0 : 0.8;
    star.push_back({r * std::cos(a), r * std::sin(a), 0.3 * r * std::cos(a)});  // tilted plane
  }
  const auto t = triangulate_polygon(star);
  EXPECT_EQ(t.size(), 8u);
  std::vector<glm::dvec3> flat;
  for (const auto& p : star) flat.push_back({p.x, p.y, 0});
  EXPECT_NEAR(triangles_area(flat, t), shoelace(flat), 1e-9);
}

}  // namespace
}  // namespace cgw
