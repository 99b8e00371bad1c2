// Analytic form factors: the closed forms of radiosity/closed_forms.h, where a pair of surfaces
// is one of their configurations:
//   1. coplanar, or one behind the other's plane: 0 (a plane does not see itself; a surface
//      seen from behind receives nothing),
//   2. equal rectangles, parallel and directly opposite, facing each other: Howell C-11,
//   3. rectangles at a right angle sharing a whole edge, facing each other: Howell C-14,
//   4. anything else: no closed form, a UsageError that says which pair and what to use instead.
// Occlusion is not looked at: the reference holds for scenes where nothing stands between two
// surfaces (a box seen from inside).
#include <algorithm>
#include <cmath>
#include <sstream>

#include "radiosity/closed_forms.h"
#include "radiosity/form_factor/form_factor_method.h"

namespace cgw {

namespace {

// Relative to a surface's size: how far corners may be apart and still be the same point.
constexpr double kSamePointFraction = 1e-9;
constexpr double kRightAngleCosine = 1e-9;

struct Rectangle {
  std::vector<glm::dvec3> corners;
  glm::dvec3 normal{0.0}, centre{0.0};
  double size = 0.0;  // the longer side
};

bool is_rectangle(const std::vector<glm::dvec3>& c) {
  if (c.size() != 4) return false;
  for (std::size_t i = 0; i < 4; ++i) {
    const glm::dvec3 a = c[(i + 1) % 4] - c[i], b = c[(i + 3) % 4] - c[i];
    if (std::abs(glm::dot(glm::normalize(a), glm::normalize(b))) > kRightAngleCosine) return false;
  }
  return true;
}

bool same_point(const glm::dvec3& a, const glm::dvec3& b, double size) {
  return glm::length(a - b) <= kSamePointFraction * size;
}

double plane_distance(const Rectangle& r, const glm::dvec3& p) {
  return glm::dot(r.normal, p - r.centre);
}

[[noreturn]] void no_closed_form(std::size_t element, const RadiosityMesh& mesh, std::size_t patch,
                                 const std::string& why) {
  std::ostringstream message;
  message << "analytic form factors: element " << element << " (on polygon "
          << mesh.patch_of(element).polygon << ") and patch " << patch << " (on polygon "
          << mesh.patches[patch].polygon << ") " << why
          << "; closed forms exist for rectangles directly opposite or at a right angle along a "
             "shared edge (a box meshed one patch per face): use hemicube or ray-cast here";
  throw UsageError(message.str());
}

class PreparedAnalytic final : public PreparedFormFactors {
 public:
  explicit PreparedAnalytic(const RadiosityMesh& mesh) : mesh_(mesh) {}

  void row(std::size_t element, std::vector<double>& row, FormFactorCounts& counts) const override {
    const Rectangle from =
        rectangle(mesh_.corners_of(mesh_.elements[element]), mesh_.patch_of(element).normal);
    for (std::size_t j = 0; j < mesh_.patches.size(); ++j) {
      const RadiosityPatch& p = mesh_.patches[j];
      const Rectangle to = rectangle(p.corners, p.normal);
      const double size = std::max(from.size, to.size);
      const bool coplanar =
          std::all_of(to.corners.begin(), to.corners.end(), [&](const glm::dvec3& c) {
            return std::abs(plane_distance(from, c)) <= kSamePointFraction * size;
          });
      if (coplanar || plane_distance(from, to.centre) <= 0.0 ||
          plane_distance(to, from.centre) <= 0.0) {
        continue;  // 1.
      }
      if (!is_rectangle(from.corners) || !is_rectangle(to.corners))
        no_closed_form(element, mesh_, j, "are not both rectangles");
      ++counts.closed_forms;
      const double facing = glm::dot(from.normal, to.normal);
      if (std::abs(facing + 1.0) <= kRightAngleCosine) {
        row[j] = opposite(from, to, element, j);
      } else if (std::abs(facing) <= kRightAngleCosine) {
        row[j] = at_right_angle(from, to, element, j);
      } else {
        no_closed_form(element, mesh_, j, "are neither parallel nor at a right angle");
      }
    }
  }

 private:
  static Rectangle rectangle(std::vector<glm::dvec3> corners, const glm::dvec3& normal) {
    Rectangle r;
    r.normal = normal;
    r.centre = polygon_centroid(corners);
    for (std::size_t i = 0; i < corners.size(); ++i)
      r.size = std::max(r.size, glm::length(corners[(i + 1) % corners.size()] - corners[i]));
    r.corners = std::move(corners);
    return r;
  }

  // 2. Every corner of `to`, moved onto the plane of `from`, is a corner of `from`.
  double opposite(const Rectangle& from, const Rectangle& to, std::size_t element,
                  std::size_t patch) const {
    const double c = plane_distance(from, to.centre);
    for (const glm::dvec3& q : to.corners) {
      const glm::dvec3 dropped = q - c * from.normal;
      const bool matched =
          std::any_of(from.corners.begin(), from.corners.end(),
                      [&](const glm::dvec3& p) { return same_point(p, dropped, from.size); });
      if (!matched) no_closed_form(element, mesh_, patch, "are parallel but not directly opposite");
    }
    return parallel_rectangles_form_factor(glm::length(from.corners[1] - from.corners[0]),
                                           glm::length(from.corners[3] - from.corners[0]), c);
  }

  // 3. Two corners adjacent in both are shared: the common edge.
  double at_right_angle(const Rectangle& from, const Rectangle& to, std::size_t element,
                        std::size_t patch) const {
    const double size = std::max(from.size, to.size);
    for (std::size_t i = 0; i < 4; ++i) {
      const glm::dvec3 a = from.corners[i], b = from.corners[(i + 1) % 4];
      for (std::size_t k = 0; k < 4; ++k) {
        const glm::dvec3 p = to.corners[k], q = to.corners[(k + 1) % 4];
        const bool shared = (same_point(a, q, size) && same_point(b, p, size)) ||
                            (same_point(a, p, size) && same_point(b, q, size));
        if (!shared) continue;
        const double l = glm::length(b - a);
        const double w = glm::length(from.corners[(i + 2) % 4] - b);
        const double h = glm::length(to.corners[(k + 2) % 4] - q);
        return perpendicular_rectangles_form_factor(l, w, h);
      }
    }
    no_closed_form(element, mesh_, patch, "are at a right angle but share no whole edge");
  }

  const RadiosityMesh& mesh_;
};

class Analytic final : public FormFactorMethod {
 public:
  std::unique_ptr<PreparedFormFactors> prepare(const RadiosityMesh& mesh) const override {
    return std::make_unique<PreparedAnalytic>(mesh);
  }
};

}  // namespace

FormFactorInfo analytic_form_factor_info() {
  FormFactorInfo info;
  info.name = "analytic";
  info.summary =
      "closed forms for rectangles directly opposite or at a right angle along a shared edge "
      "(an unoccluded box): the reference where it applies";
  info.is_reference = true;
  info.create = [](const OptionValues&) { return std::make_unique<Analytic>(); };
  return info;
}

}  // namespace cgw
