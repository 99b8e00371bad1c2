#include "radiosity/display.h"

#include <algorithm>

#include "color/srgb.h"
#include "measure/image_error.h"
#include "measure/visualize.h"
#include "pipeline/screen_scene.h"
#include "shading/surface_buffer.h"
#include "visibility/run.h"

namespace cgw {

namespace {
// The row's own patch, which sees none of itself, in magenta; the others black (F = 0), then the
// heat ramp from its first blue (F just above 0) to white (the row's largest F).
const glm::dvec3 kRowPatchColour{1.0, 0.0, 1.0};
constexpr double kHeatRampStart = 1.0 / 6.0;
// The unfolded hemicube's corners, which no face covers.
const glm::vec3 kOffTheHemicube{0.18f};
}  // namespace

std::string_view to_string(RadiosityDisplay display) {
  return display == RadiosityDisplay::flat ? "flat" : "gouraud";
}

std::optional<RadiosityDisplay> radiosity_display_from_string(std::string_view name) {
  if (name == "flat") return RadiosityDisplay::flat;
  if (name == "gouraud") return RadiosityDisplay::gouraud;
  return std::nullopt;
}

Image8 RadiosityImage::image() const { return encode_srgb(color, width, height); }

double auto_exposure(const RadiosityRun& run) {
  double brightest = 0.0, brightest_unlit = 0.0;
  for (std::size_t e = 0; e < run.element_display.size(); ++e) {
    const glm::dvec3& b = run.element_display[e];
    const double m = std::max({b.x, b.y, b.z});
    brightest = std::max(brightest, m);
    const glm::dvec3& emission = run.mesh.patch_of(e).emission;
    if (emission.x <= 0.0 && emission.y <= 0.0 && emission.z <= 0.0)
      brightest_unlit = std::max(brightest_unlit, m);
  }
  const double reference = brightest_unlit > 0.0 ? brightest_unlit : brightest;
  return reference > 0.0 ? 1.0 / reference : 1.0;
}

namespace {

// 1.-3. for any per-element colours (linear RGB): flat when `vertex_colours` is empty, else
// Gouraud from one colour per mesh vertex.
std::vector<glm::vec3> draw_elements(const Scene& scene, const RadiosityMesh& mesh,
                                     const std::vector<glm::dvec3>& element_colours,
                                     const std::vector<glm::dvec3>& vertex_colours,
                                     const std::string& visibility_name, int& width, int& height) {
  const VisibilityAlgorithmInfo& visibility = VisibilityRegistry::instance().get(visibility_name);
  // 1.
  Scene elements;
  std::vector<std::vector<glm::dvec3>> corner_colours(mesh.elements.size());
  elements.source = scene.source;
  elements.image = scene.image;
  elements.camera = scene.camera;
  for (std::size_t e = 0; e < mesh.elements.size(); ++e) {
    const RadiosityElement& element = mesh.elements[e];
    Polygon p;
    p.id = PolygonId(e + 1);
    p.vertices = mesh.corners_of(element);
    p.color = glm::vec3(element_colours[e]);
    for (const std::uint32_t v : element.vertices) {
      if (vertex_colours.empty()) continue;
      corner_colours[e].push_back(vertex_colours[v]);
      p.vertex_colors.push_back(glm::vec3(vertex_colours[v]));
    }
    p.origin = "elements[" + std::to_string(e) + "]";
    elements.polygons.push_back(std::move(p));
  }
  // 2.
  const ScreenScene screen = build_screen_scene(elements);
  const VisibilityRun seen = run_visibility(visibility, {}, screen, 1);
  // 3.
  width = seen.frame.width;
  height = seen.frame.height;
  std::vector<glm::vec3> out(seen.frame.pixel_count(), scene.image.background);
  if (vertex_colours.empty()) {
    for (std::size_t k = 0; k < out.size(); ++k) {
      const PolygonId id = seen.frame.ids[k];
      if (id != kBackgroundId) out[k] = elements.polygons[id - 1].color;
    }
    return out;
  }
  const SurfaceBuffer surface =
      build_surface_buffer(elements, screen, seen.frame, Interpolation::perspective);
  for (std::size_t k = 0; k < out.size(); ++k) {
    const PolygonId id = surface.ids[k];
    if (id != kBackgroundId) out[k] = glm::vec3(surface.interpolate(k, corner_colours[id - 1]));
  }
  return out;
}

glm::dvec3 linear_heat(double t) {
  const Rgb8 c = heat_color(t);
  return {srgb_to_linear(float(c.r) / 255.0f), srgb_to_linear(float(c.g) / 255.0f),
          srgb_to_linear(float(c.b) / 255.0f)};
}

}  // namespace

RadiosityImage render_radiosity(const Scene& scene, const RadiosityRun& run,
                                RadiosityDisplay display, const DisplayOptions& options) {
  RadiosityImage out;
  out.exposure = options.exposure > 0.0 ? options.exposure : auto_exposure(run);
  std::vector<glm::dvec3> elements(run.element_display.size()), vertices;
  for (std::size_t e = 0; e < elements.size(); ++e)
    elements[e] = run.element_display[e] * out.exposure;
  if (display == RadiosityDisplay::gouraud) {
    for (const glm::dvec3& v : run.vertex_display) vertices.push_back(v * out.exposure);
  }
  out.color =
      draw_elements(scene, run.mesh, elements, vertices, options.visibility, out.width, out.height);
  return out;
}

RadiosityImage render_form_factor_row(const Scene& scene, const RadiosityRun& run,
                                      std::size_t patch, const DisplayOptions& options) {
  if (patch >= run.system.patches)
    throw UsageError("form-factor row: patch " + std::to_string(patch) + " of " +
                     std::to_string(run.system.patches) + " (0 to " +
                     std::to_string(run.system.patches == 0 ? 0 : run.system.patches - 1) + ")");
  double largest = 0.0;
  for (std::size_t q = 0; q < run.system.patches; ++q)
    largest = std::max(largest, run.system.form_factor(patch, q));
  std::vector<glm::dvec3> elements(run.mesh.elements.size());
  for (std::size_t e = 0; e < elements.size(); ++e) {
    const std::size_t q = run.mesh.elements[e].patch;
    const double f = run.system.form_factor(patch, q);
    elements[e] = q == patch ? kRowPatchColour
                  : f > 0.0  ? linear_heat(kHeatRampStart + (1.0 - kHeatRampStart) * f / largest)
                             : glm::dvec3(0.0);
  }
  RadiosityImage out;
  out.exposure = largest > 0.0 ? 1.0 / largest : 1.0;
  out.color =
      draw_elements(scene, run.mesh, elements, {}, options.visibility, out.width, out.height);
  return out;
}

RadiosityImage render_hemicube(const RadiosityRun& run, const HemicubeFaces& faces,
                               double exposure) {
  RadiosityImage out;
  out.exposure = exposure > 0.0 ? exposure : auto_exposure(run);
  out.width = out.height = 2 * faces.resolution;
  const std::vector<std::size_t> unfolded = unfold_hemicube(faces);
  const std::size_t per_face = std::size_t(faces.resolution) * std::size_t(faces.resolution);
  out.color.assign(unfolded.size(), kOffTheHemicube);
  for (std::size_t k = 0; k < unfolded.size(); ++k) {
    if (unfolded[k] == kNotOnTheHemicube) continue;
    const PolygonId id = faces.faces[unfolded[k] / per_face].ids[unfolded[k] % per_face];
    if (id == kBackgroundId) {
      out.color[k] = glm::vec3(0.0f);
      continue;
    }
    const std::size_t q = id - 1;
    out.color[k] =
        glm::vec3((run.solution.radiosity[q] + run.system.reflectance[q] * run.solution.ambient) *
                  out.exposure);
  }
  return out;
}

}  // namespace cgw
