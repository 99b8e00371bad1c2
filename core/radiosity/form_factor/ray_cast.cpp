// Ray-cast form factors, area to area by sampling the element, with visibility by shadow rays
// through the world-space caster over the patches (accel/world_rays.h, leaving the element's own
// patch by `exclude`). Points on a quadrilateral come from the bilinear map of the unit square
// onto its corners (a triangle is a quadrilateral with two corners at one point), stratified on a
// grid and jittered, weighted by the map's area element. Two kernels:
//   contour (the default; Baum, Rushmeier and Winget 1989, "Improving radiosity solutions through
//            the use of analytically determined form-factors"):
//     1. sqrt(samples) points x on the element,
//     2. at each, the exact factor from the point to the patch by Lambert's contour integral
//        F(x) = 1/(2 pi) sum over the edges of beta_k n_i . (R_k x R_k+1) / |R_k x R_k+1|
//        (R_k the corners seen from x, beta_k the angle between them), the patch first clipped to
//        the half-space in front of x,
//     3. times the fraction of samples / sqrt(samples) shadow rays from x to points on the patch
//        that arrive,
//     4. F_ij = the area-weighted mean of F(x) x visible(x) over the points;
//     bounded everywhere, so the estimate converges as fast where patches meet as anywhere.
//   point (the textbook double integral by Monte Carlo):
//     1. `samples` point pairs, stratum k on the element with a shuffled stratum on the patch,
//     2. the kernel cos(theta_i) cos(theta_j) / (pi r^2) times visibility,
//     3. F_ij = 1/A_i x the mean of kernel x both area elements;
//     unbiased, but along a shared edge (r -> 0) its variance is infinite: one pair near the edge
//     moves a factor by percents.
// Deterministic: each element-patch pair's random numbers are seeded by the pair.
#include <algorithm>
#include <cmath>
#include <numbers>
#include <random>

#include "accel/world_rays.h"
#include "radiosity/form_factor/form_factor_method.h"

namespace cgw {

namespace {

constexpr int kMaxSamples = 65536;
// The shadow ray stops this fraction of its length short of either end.
constexpr double kEndGap = 1e-7;

struct SurfacePoint {
  glm::dvec3 point{0.0};
  double area_element = 0.0;  // |dp/du x dp/dv|
};

SurfacePoint point_on(const std::vector<glm::dvec3>& c, double u, double v) {
  const glm::dvec3 p0 = c[0], p1 = c[1], p2 = c[2], p3 = c.size() > 3 ? c[3] : c[2];
  const glm::dvec3 p = (1 - u) * (1 - v) * p0 + u * (1 - v) * p1 + u * v * p2 + (1 - u) * v * p3;
  const glm::dvec3 du = (1 - v) * (p1 - p0) + v * (p2 - p3);
  const glm::dvec3 dv = (1 - u) * (p3 - p0) + u * (p2 - p1);
  return {p, glm::length(glm::cross(du, dv))};
}

// Point k of a stratified, jittered set of `count` on a grid `side` wide.
SurfacePoint stratified_point(const std::vector<glm::dvec3>& corners, int k, int side,
                              std::mt19937_64& random) {
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  const double u = (k % side + unit(random)) / side;
  const double v = ((k / side) % side + unit(random)) / side;
  return point_on(corners, u, v);
}

// Lambert's contour integral from the point x with normal n to the polygon, clipped to the
// half-space dot(n, p - x) >= 0 first (Sutherland-Hodgman against one plane).
double point_to_polygon(const glm::dvec3& x, const glm::dvec3& n,
                        const std::vector<glm::dvec3>& polygon) {
  std::vector<glm::dvec3> clipped;
  for (std::size_t k = 0; k < polygon.size(); ++k) {
    const glm::dvec3& a = polygon[k];
    const glm::dvec3& b = polygon[(k + 1) % polygon.size()];
    const double da = glm::dot(n, a - x), db = glm::dot(n, b - x);
    if (da >= 0.0) clipped.push_back(a);
    if ((da >= 0.0) != (db >= 0.0)) clipped.push_back(a + (b - a) * (da / (da - db)));
  }
  if (clipped.size() < 3) return 0.0;
  double sum = 0.0;
  for (std::size_t k = 0; k < clipped.size(); ++k) {
    const glm::dvec3 r0 = clipped[k] - x, r1 = clipped[(k + 1) % clipped.size()] - x;
    const glm::dvec3 c = glm::cross(r0, r1);
    const double length = glm::length(c);
    if (!(length > 0.0)) continue;
    sum += std::atan2(length, glm::dot(r0, r1)) * glm::dot(n, c) / length;
  }
  return std::abs(sum) / (2.0 * std::numbers::pi);
}

struct Settings {
  int samples = 16;
  bool contour = true;
  std::string caster = "bvh-fast";
};

class PreparedRayCast final : public PreparedFormFactors {
 public:
  PreparedRayCast(const RadiosityMesh& mesh, const Settings& settings)
      : mesh_(mesh), settings_(settings) {
    patches_.source = mesh.source;
    for (std::size_t j = 0; j < mesh.patches.size(); ++j) {
      Polygon p;
      p.id = PolygonId(j + 1);
      p.vertices = mesh.patches[j].corners;
      p.origin = "patches[" + std::to_string(j) + "]";
      patches_.polygons.push_back(std::move(p));
    }
    caster_ = make_world_caster(settings.caster, patches_);
  }

  void row(std::size_t element, std::vector<double>& row, FormFactorCounts& counts) const override {
    WorldRayCounts ray_counts;
    const RadiosityElement& e = mesh_.elements[element];
    // The contour kernel's points on the element, the same for every patch: then at each point
    // the factors to the patches of a closed scene add up to 1, as they do in the integral.
    std::mt19937_64 element_random(std::uint64_t(element) * 0x9E3779B97F4A7C15ull + 1);
    const std::vector<SurfacePoint> points =
        settings_.contour ? element_points(e, element_random) : std::vector<SurfacePoint>{};
    for (std::size_t j = 0; j < mesh_.patches.size(); ++j) {
      if (j == e.patch) continue;
      const RadiosityPatch& to = mesh_.patches[j];
      // Facing each other at all? (Both are planar: the sign of a plane distance is exact.)
      if (glm::dot(to.normal, e.centre - to.centre) <= 0.0) continue;
      std::mt19937_64 random(std::uint64_t(element) * 0x9E3779B97F4A7C15ull ^ std::uint64_t(j));
      row[j] = settings_.contour ? contour(e, points, j, random, ray_counts)
                                 : point_pairs(e, j, random, ray_counts);
    }
    counts.rays += ray_counts.rays;
    counts.triangle_tests += ray_counts.triangle_tests;
  }

 private:
  bool visible(const RadiosityElement& e, const glm::dvec3& x, const glm::dvec3& y,
               WorldRayCounts& counts) const {
    WorldRay ray;
    ray.origin = x;
    ray.direction = y - x;
    ray.t_min = kEndGap;
    ray.t_max = 1.0 - kEndGap;
    ray.exclude = PolygonId(e.patch + 1);
    return !caster_->occluded(ray, counts);
  }

  // 1. sqrt(samples) stratified points on the element.
  std::vector<SurfacePoint> element_points(const RadiosityElement& e,
                                           std::mt19937_64& random) const {
    const std::vector<glm::dvec3> from = mesh_.corners_of(e);
    const int side = std::max(1, int(std::lround(std::sqrt(std::sqrt(double(settings_.samples))))));
    std::vector<SurfacePoint> points;
    for (int k = 0; k < side * side; ++k) points.push_back(stratified_point(from, k, side, random));
    return points;
  }

  double contour(const RadiosityElement& e, const std::vector<SurfacePoint>& points, std::size_t j,
                 std::mt19937_64& random, WorldRayCounts& counts) const {
    const RadiosityPatch& to = mesh_.patches[j];
    const glm::dvec3 n_i = mesh_.patches[e.patch].normal;
    const int rays = std::max(1, settings_.samples / int(points.size()));
    const int ray_side = std::max(1, int(std::lround(std::sqrt(double(rays)))));
    double sum = 0.0, weight = 0.0;
    for (const SurfacePoint& x : points) {
      // 2.
      weight += x.area_element;
      const double f = point_to_polygon(x.point, n_i, to.corners);
      if (f == 0.0) continue;
      // 3.
      int arrived = 0;
      for (int t = 0; t < rays; ++t) {
        const SurfacePoint y = stratified_point(to.corners, t, ray_side, random);
        arrived += visible(e, x.point, y.point, counts) ? 1 : 0;
      }
      sum += x.area_element * f * arrived / rays;
    }
    // 4.
    return weight > 0.0 ? sum / weight : 0.0;
  }

  double point_pairs(const RadiosityElement& e, std::size_t j, std::mt19937_64& random,
                     WorldRayCounts& counts) const {
    const std::vector<glm::dvec3> from = mesh_.corners_of(e);
    const RadiosityPatch& to = mesh_.patches[j];
    const glm::dvec3 n_i = mesh_.patches[e.patch].normal;
    const int n = settings_.samples;
    const int side = std::max(1, int(std::lround(std::sqrt(double(n)))));
    std::vector<int> order(std::size_t(n), 0);
    for (int k = 0; k < n; ++k) order[std::size_t(k)] = k;
    std::shuffle(order.begin(), order.end(), random);
    double sum = 0.0;
    for (int k = 0; k < n; ++k) {
      // 1.
      const SurfacePoint x = stratified_point(from, k, side, random);
      const SurfacePoint y = stratified_point(to.corners, order[std::size_t(k)], side, random);
      // 2. (cos_i and cos_j below are each still scaled by r.)
      const glm::dvec3 d = y.point - x.point;
      const double r2 = glm::dot(d, d);
      if (!(r2 > 0.0)) continue;
      const double cos_i = glm::dot(n_i, d), cos_j = -glm::dot(to.normal, d);
      if (cos_i <= 0.0 || cos_j <= 0.0 || !visible(e, x.point, y.point, counts)) continue;
      sum += cos_i * cos_j / (std::numbers::pi * r2 * r2) * x.area_element * y.area_element;
    }
    // 3.
    return sum / (double(n) * e.area);
  }

  const RadiosityMesh& mesh_;
  Settings settings_;
  Scene patches_;
  std::unique_ptr<WorldRayCaster> caster_;
};

}  // namespace

FormFactorInfo ray_cast_form_factor_info() {
  FormFactorInfo info;
  info.name = "ray-cast";
  info.summary =
      "area to area by sampling the element: the exact point-to-patch factor (contour integral) "
      "or the point-pair kernel, visibility by shadow rays through the world-space caster";
  info.options = {
      {"samples",
       "shadow rays per element and patch, 1 to 65536 (contour: sqrt of them points on the "
       "element, each casting the rest; point: point pairs)",
       "16",
       {}},
      {"kernel",
       "contour: the exact point-to-patch factor at each point (bounded); point: the plain "
       "kernel (unbiased, unbounded along shared edges)",
       "contour",
       {"contour", "point"}},
      {"caster", "the world-space ray caster", "bvh-fast", {"brute-force", "kdtree", "bvh-fast"}},
  };
  info.create = [](const OptionValues& o) {
    Settings s;
    s.samples = int(whole_number_option("ray-cast", o, "samples", 1, kMaxSamples));
    s.contour = o.at("kernel") == "contour";
    s.caster = o.at("caster");
    return std::make_unique<MethodWithSettings<PreparedRayCast, Settings>>(std::move(s));
  };
  return info;
}

}  // namespace cgw
