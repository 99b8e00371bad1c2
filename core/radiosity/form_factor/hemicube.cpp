// Hemicube form factors (Cohen and Greenberg 1985), for each element:
//   1. a camera at the element's centre for each of the five faces of the hemicube: 90 degrees
//      wide, looking along the normal (top) and along the four directions of the element's
//      plane (sides, the normal up),
//   2. the patches drawn on each face by any registered visibility algorithm (the same screen
//      scene and the same id buffer as every other frame: visibility/run.h),
//   3. each pixel's delta form factor (hemicube.h) added to the patch whose front it sees; a
//      patch seen from behind, or the background, takes nothing.
// The visibility algorithm's depth precision and the pixel grid are the method's error: the
// aliasing of patch outlines against the pixels, which shrinks as the resolution grows.
#include "radiosity/form_factor/hemicube.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <numbers>

#include "pipeline/screen_scene.h"
#include "radiosity/form_factor/form_factor_method.h"
#include "visibility/run.h"

namespace cgw {

namespace {

constexpr int kMaxResolution = 4096;
// The near plane as a fraction of the scene's extent: close enough not to clip neighbours that
// matter, far enough for the depth formats to keep their precision.
constexpr double kNearFraction = 1e-4;
constexpr double kFarFactor = 2.0;

double face_coordinate(int pixel, int resolution) {
  return -1.0 + (pixel + 0.5) * 2.0 / resolution;
}

struct Settings {
  int resolution = 128;
  const VisibilityAlgorithmInfo* visibility = nullptr;
  OptionValues visibility_options;
};

Settings hemicube_settings(const OptionValues& o) {
  Settings s;
  s.resolution = int(whole_number_option("hemicube", o, "resolution", 1, kMaxResolution));
  s.visibility = &VisibilityRegistry::instance().get(o.at("visibility"));
  if (!o.at("depth-format").empty()) s.visibility_options["depth-format"] = o.at("depth-format");
  resolve_options(s.visibility->name, s.visibility->options, s.visibility_options);
  return s;
}

class PreparedHemicube final : public PreparedFormFactors {
 public:
  PreparedHemicube(const RadiosityMesh& mesh, const Settings& settings)
      : mesh_(mesh), settings_(settings), weights_(hemicube_weights(settings.resolution)) {
    glm::dvec3 lo(std::numeric_limits<double>::infinity()), hi(-lo);
    for (const glm::dvec3& v : mesh.vertices) lo = glm::min(lo, v), hi = glm::max(hi, v);
    const double extent = mesh.vertices.empty() ? 1.0 : std::max(glm::length(hi - lo), 1e-300);
    patches_.source = mesh.source;
    patches_.image.width = patches_.image.height = settings.resolution;
    patches_.camera.fovy_deg = 90.0;
    patches_.camera.near = kNearFraction * extent;
    patches_.camera.far = kFarFactor * extent;
    for (std::size_t j = 0; j < mesh.patches.size(); ++j) {
      Polygon p;
      p.id = PolygonId(j + 1);
      p.vertices = mesh.patches[j].corners;
      p.origin = "patches[" + std::to_string(j) + "]";
      patches_.polygons.push_back(std::move(p));
    }
  }

  void row(std::size_t element, std::vector<double>& row, FormFactorCounts& counts) const override {
    const HemicubeFaces faces = draw(element);
    counts.hemicube_faces += faces.faces.size();
    const int r = settings_.resolution;
    // 3. Each pixel's delta form factor to the patch whose front it sees.
    for (std::size_t f = 0; f < faces.faces.size(); ++f) {
      const std::vector<double>& w = f == 0 ? weights_.top : weights_.side;
      const int rows = f == 0 ? r : (r + 1) / 2;
      for (int j = 0; j < rows; ++j) {
        for (int i = 0; i < r; ++i) {
          const std::size_t k = std::size_t(j) * std::size_t(r) + std::size_t(i);
          const PolygonId id = faces.faces[f].ids[k];
          if (id == kBackgroundId) continue;
          row[id - 1] += w[k];
          ++counts.hemicube_pixels;
        }
      }
    }
  }

  // 1. and 2.: the five faces of the element's hemicube, each pixel the patch (index + 1) whose
  // front it sees there, 0 for nothing or a back.
  HemicubeFaces draw(std::size_t element) const {
    const RadiosityElement& e = mesh_.elements[element];
    const RadiosityPatch& own = mesh_.patches[e.patch];
    HemicubeFaces out;
    out.resolution = settings_.resolution;
    out.normal = own.normal;
    out.u = glm::normalize(own.corners[1] - own.corners[0]);
    out.v = glm::cross(out.normal, out.u);
    // The top along the normal (u up in its image), then the sides along +u, -u, +v, -v (the
    // normal up).
    const std::array<glm::dvec3, 5> looks = {out.normal, out.u, -out.u, out.v, -out.v};
    std::vector<char> front(mesh_.patches.size());
    for (std::size_t j = 0; j < mesh_.patches.size(); ++j) {
      front[j] = glm::dot(mesh_.patches[j].normal, e.centre - mesh_.patches[j].centre) > 0.0;
    }
    Scene scene = patches_;
    const int r = settings_.resolution;
    for (std::size_t f = 0; f < looks.size(); ++f) {
      scene.camera.eye = e.centre;
      scene.camera.target = e.centre + looks[f];
      scene.camera.up = f == 0 ? out.u : out.normal;
      const ScreenScene screen = build_screen_scene(scene, r, r);
      const VisibilityRun run =
          run_visibility(*settings_.visibility, settings_.visibility_options, screen, 1);
      HemicubeFace& face = out.faces[f];
      face.forward = looks[f];
      face.up = scene.camera.up;
      face.ids = run.frame.ids;
      for (PolygonId& id : face.ids) {
        if (id != kBackgroundId && !front[id - 1]) id = kBackgroundId;
      }
    }
    return out;
  }

 private:
  const RadiosityMesh& mesh_;
  Settings settings_;
  HemicubeWeights weights_;
  Scene patches_;  // the patches as polygons, id = patch index + 1
};

}  // namespace

double hemicube_top_delta(double x, double y, double pixel_area) {
  const double d = x * x + y * y + 1.0;
  return pixel_area / (std::numbers::pi * d * d);
}

double hemicube_side_delta(double y, double z, double pixel_area) {
  const double d = y * y + z * z + 1.0;
  return z * pixel_area / (std::numbers::pi * d * d);
}

double HemicubeWeights::sum() const {
  double s = 0.0;
  for (const double w : top) s += w;
  for (const double w : side) s += 4.0 * w;
  return s;
}

HemicubeWeights hemicube_weights(int resolution) {
  HemicubeWeights h;
  h.resolution = resolution;
  const std::size_t n = std::size_t(resolution) * std::size_t(resolution);
  h.top.assign(n, 0.0);
  h.side.assign(n, 0.0);
  const double pixel_area = 4.0 / (double(resolution) * double(resolution));
  for (int j = 0; j < resolution; ++j) {
    // Window rows run down; the face's coordinate runs up.
    const double up = -face_coordinate(j, resolution);
    for (int i = 0; i < resolution; ++i) {
      const double across = face_coordinate(i, resolution);
      const std::size_t k = std::size_t(j) * std::size_t(resolution) + std::size_t(i);
      h.top[k] = hemicube_top_delta(across, up, pixel_area);
      if (up > 0.0) h.side[k] = hemicube_side_delta(across, up, pixel_area);
    }
  }
  return h;
}

HemicubeFaces draw_hemicube(const RadiosityMesh& mesh, std::size_t element,
                            const OptionValues& options) {
  if (element >= mesh.elements.size())
    throw UsageError("hemicube: element " + std::to_string(element) + " of " +
                     std::to_string(mesh.elements.size()));
  const FormFactorInfo info = hemicube_form_factor_info();
  return PreparedHemicube(mesh,
                          hemicube_settings(resolve_options(info.name, info.options, options)))
      .draw(element);
}

std::vector<std::size_t> unfold_hemicube(const HemicubeFaces& h) {
  const int r = h.resolution;
  std::vector<std::size_t> out(std::size_t(2 * r) * std::size_t(2 * r), kNotOnTheHemicube);
  for (int row = 0; row < 2 * r; ++row) {
    for (int col = 0; col < 2 * r; ++col) {
      // The canvas spans [-2, 2]^2: the top face [-1, 1]^2 in the middle, x along v, y (down)
      // along -u; each side folded out from its edge, the horizon at the canvas's border.
      const double x = -2.0 + (col + 0.5) * 2.0 / r, y = -2.0 + (row + 0.5) * 2.0 / r;
      const bool outside_x = std::abs(x) > 1.0, outside_y = std::abs(y) > 1.0;
      if (outside_x && outside_y) continue;  // a corner: no face
      std::size_t f = 0;
      glm::dvec3 d = x * h.v - y * h.u + h.normal;
      if (outside_y) {
        f = y < 0.0 ? 1 : 2;
        d = (y < 0.0 ? h.u : -h.u) + x * h.v + (2.0 - std::abs(y)) * h.normal;
      } else if (outside_x) {
        f = x > 0.0 ? 3 : 4;
        d = (x > 0.0 ? h.v : -h.v) - y * h.u + (2.0 - std::abs(x)) * h.normal;
      }
      // Where the direction falls in that face's image.
      const HemicubeFace& face = h.faces[f];
      const glm::dvec3 right = glm::cross(face.forward, face.up);
      const double depth = glm::dot(d, face.forward);
      const int i = int(std::floor((glm::dot(d, right) / depth + 1.0) * 0.5 * r));
      const int j = int(std::floor((1.0 - glm::dot(d, face.up) / depth) * 0.5 * r));
      if (i < 0 || j < 0 || i >= r || j >= r) continue;
      out[std::size_t(row) * std::size_t(2 * r) + std::size_t(col)] =
          f * std::size_t(r) * std::size_t(r) + std::size_t(j) * std::size_t(r) + std::size_t(i);
    }
  }
  return out;
}

FormFactorInfo hemicube_form_factor_info() {
  FormFactorInfo info;
  info.name = "hemicube";
  info.summary =
      "Cohen and Greenberg 1985: the patches drawn on the five faces of a half cube by any "
      "visibility algorithm, each pixel worth its delta form factor";
  info.options = {
      {"resolution", "pixels along each face's edge, 1 to 4096", "128", {}},
      {"visibility",
       "the visibility algorithm that draws the faces (any registered one)",
       "zbuffer",
       {}},
      {"depth-format",
       "the visibility algorithm's depth format, where it has that option (empty: its default)",
       "",
       {}},
  };
  info.create = [](const OptionValues& o) {
    return std::make_unique<MethodWithSettings<PreparedHemicube, Settings>>(hemicube_settings(o));
  };
  return info;
}

}  // namespace cgw
