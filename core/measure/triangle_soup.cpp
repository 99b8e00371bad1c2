#include "measure/triangle_soup.h"

#include <cmath>
#include <numbers>
#include <random>

namespace cgw {
namespace {

constexpr double kNearestDepth = 2.0;  // eye-space distance range of the triangles
constexpr double kFarthestDepth = 10.0;
constexpr double kFovyDeg = 60.0;

}  // namespace

std::string triangle_soup_name(const TriangleSoupSpec& spec) {
  return "soup-" + std::to_string(spec.triangles) +
         (spec.pixels_per_triangle > 0.0
              ? "-px" + std::to_string(static_cast<int>(spec.pixels_per_triangle))
              : "-dc" + std::to_string(static_cast<int>(spec.depth_complexity)));
}

Scene make_triangle_soup(const TriangleSoupSpec& spec) {
  Scene s;
  s.source = triangle_soup_name(spec);
  s.image.width = spec.width;
  s.image.height = spec.height;
  s.camera.eye = {0, 0, 0};
  s.camera.target = {0, 0, -1};
  s.camera.fovy_deg = kFovyDeg;
  s.camera.near = 1.0;
  s.camera.far = 2.0 * kFarthestDepth;
  const double pixels = static_cast<double>(spec.width) * spec.height;
  const double area_px = spec.pixels_per_triangle > 0.0
                             ? spec.pixels_per_triangle
                             : spec.depth_complexity * pixels / static_cast<double>(spec.triangles);
  const double tan_y = std::tan(kFovyDeg * std::numbers::pi / 360.0);
  const double px_per_unit_at_1 = spec.height / (2.0 * tan_y);  // at eye distance 1
  const double aspect = static_cast<double>(spec.width) / spec.height;

  std::mt19937 rng(spec.seed);
  std::uniform_real_distribution<double> unit(-1.0, 1.0);
  std::uniform_real_distribution<double> depth(kNearestDepth, kFarthestDepth);
  std::uniform_real_distribution<double> angle(0.0, 2.0 * std::numbers::pi);
  s.polygons.reserve(spec.triangles);
  for (std::size_t k = 0; k < spec.triangles; ++k) {
    const double d = depth(rng);
    // An equilateral-ish triangle of circumradius r has area 1.3 r^2; choose r so its projection
    // has the asked area, and tilt it a little so depths vary across it.
    const double r_px = std::sqrt(area_px / 1.299);
    const double r = r_px / px_per_unit_at_1 * d;
    const glm::dvec3 c{unit(rng) * tan_y * aspect * d, unit(rng) * tan_y * d, -d};
    const double a = angle(rng);
    const glm::dvec3 tilt{0.3 * unit(rng), 0.3 * unit(rng), 1.0};
    Polygon p;
    p.id = static_cast<PolygonId>(k + 1);
    for (int v = 0; v < 3; ++v) {
      const double t = a + v * 2.0 * std::numbers::pi / 3.0;
      const double x = r * std::cos(t), y = r * std::sin(t);
      p.vertices.push_back(c + glm::dvec3{x, y, tilt.x * x + tilt.y * y});
    }
    p.color = default_polygon_color(p.id);
    s.polygons.push_back(std::move(p));
  }
  return s;
}

}  // namespace cgw
