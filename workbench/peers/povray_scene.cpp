#include "peers/povray_scene.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <map>
#include <sstream>

#include "geometry/triangulate.h"

namespace cgw::peers {

namespace {
constexpr double kSmallestPigment = 1e-6;

std::string num(double v) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.9g", v);
  return buf;
}
// A point or direction with z negated (left-handed).
std::string vec(const glm::dvec3& v) {
  return "<" + num(v.x) + ", " + num(v.y) + ", " + num(-v.z) + ">";
}
std::string rgb(const glm::dvec3& c) {
  return "rgb <" + num(c.x) + ", " + num(c.y) + ", " + num(c.z) + ">";
}

bool grey(const glm::dvec3& c) { return c.x == c.y && c.y == c.z; }
double mean(const glm::dvec3& c) { return (c.x + c.y + c.z) / 3.0; }

std::string texture_of(const Material& m, const std::string& illumination,
                       std::vector<std::string>& approximations) {
  if (!grey(m.kt))
    approximations.push_back(m.origin +
                             ": transmission is not grey; POV-Ray's transmit is one "
                             "number (their mean)");
  if (!grey(m.ks) && illumination != "lambert")
    approximations.push_back(m.origin +
                             ": specular is not grey; POV-Ray's highlight is one "
                             "number (their mean)");
  const double t = std::clamp(mean(m.kt), 0.0, 1.0);
  const double opacity = std::max(1.0 - t, 1e-9);
  const glm::dvec3 kd = glm::max(m.kd, glm::dvec3(kSmallestPigment));
  std::ostringstream out;
  out << "texture { pigment { rgbt <" << num(kd.x / opacity) << ", " << num(kd.y / opacity) << ", "
      << num(kd.z / opacity) << ", " << num(t) << "> }\n"
      << "    finish { ambient " << rgb(m.ka / kd) << " emission " << rgb(m.emission / kd)
      << " diffuse 1";
  const double ks = mean(m.ks);
  if (ks > 0.0 && illumination == "phong")
    out << " phong " << num(ks) << " phong_size " << num(m.exponent);
  if (ks > 0.0 && illumination == "blinn")
    out << " specular " << num(ks) << " roughness " << num(m.exponent > 0 ? 1.0 / m.exponent : 1.0);
  if (m.kr != glm::dvec3(0.0)) out << " reflection { " << rgb(m.kr) << " }";
  out << " } }\n";
  if (t > 0.0) out << "  interior { ior " << num(m.ior) << " }\n";
  return out.str();
}
}  // namespace

PovScene pov_scene(const Scene& scene, const std::string& illumination,
                   const RaytraceSettings& settings) {
  PovScene pov;
  std::ostringstream out;
  out << "// " << scene.source << ", written by workbench povray\n#version 3.7;\n"
      << "global_settings {\n  assumed_gamma 1.0\n  max_trace_level " << settings.max_depth + 1
      << "\n  adc_bailout " << num(settings.min_weight) << "\n  ambient_light "
      << rgb(scene.ambient) << "\n}\n"
      << "background { " << rgb(glm::dvec3(scene.image.background)) << " }\n";

  // The camera.
  const Camera& c = scene.camera;
  const double aspect = double(scene.image.width) / double(scene.image.height);
  out << "camera {\n";
  if (c.projection == Projection::orthographic) {
    out << "  orthographic\n  location " << vec(c.eye) << "\n  right x * "
        << num(c.ortho_height * aspect) << "\n  up y * " << num(c.ortho_height) << "\n";
  } else {
    const double half = std::tan(c.fovy_deg * M_PI / 360.0);
    out << "  perspective\n  location " << vec(c.eye) << "\n  right x * " << num(aspect)
        << "\n  up y\n  angle " << num(2.0 * std::atan(half * aspect) * 180.0 / M_PI) << "\n";
  }
  out << "  sky " << vec(c.up) << "\n  look_at " << vec(c.target) << "\n}\n";

  // The lights. POV-Ray's shadow rays pass transparent objects by their transmit (our
  // shadows=filtered); shadowless lights are our shadows=none.
  const std::string shadowless = settings.shadows == RayShadows::none ? " shadowless" : "";
  if (settings.shadows == RayShadows::rays || settings.shadows == RayShadows::stage)
    pov.approximations.push_back(
        "shadows: POV-Ray lets transparent objects pass light to what they shadow, as "
        "shadows=filtered does");
  for (const Light& l : scene.lights) {
    if (l.c0 != 1.0 || l.c1 != 0.0 || l.c2 != 0.0)
      pov.approximations.push_back(l.origin +
                                   ": distance attenuation, which POV-Ray's fading "
                                   "cannot match; left out");
    if (l.kind == LightKind::directional) {
      const glm::dvec3 far = c.target - 1e4 * glm::normalize(l.direction);
      out << "light_source { " << vec(far) << " color " << rgb(l.intensity) << " parallel point_at "
          << vec(c.target) << shadowless << " }\n";
      continue;
    }
    if (l.kind == LightKind::spot)
      pov.approximations.push_back(l.origin + ": a spot light, drawn as a point light");
    out << "light_source { " << vec(l.position) << " color " << rgb(l.intensity) << shadowless
        << " }\n";
  }
  if (scene.lights.empty()) {
    // Our headlight: a directional light from the eye.
    out << "light_source { " << vec(c.eye) << " color rgb 1 parallel point_at " << vec(c.target)
        << shadowless << " }\n";
  }

  // The geometry, one mesh per surface, scene mesh and lone polygons' material.
  std::map<std::string, std::vector<const Polygon*>> groups;
  bool textured_noted = false;
  for (const Polygon& p : scene.polygons) {
    const std::string key = p.surface >= 0    ? "surface " + std::to_string(p.surface)
                            : p.object != 0   ? "mesh " + std::to_string(p.object)
                            : p.material >= 0 ? "material " + std::to_string(p.material)
                                              : "colour " + num(p.color.r) + " " + num(p.color.g) +
                                                    " " + num(p.color.b);
    if (p.texture >= 0 && !textured_noted) {
      pov.approximations.push_back(p.origin +
                                   ": textures are not written; POV-Ray draws the "
                                   "polygons' own colours");
      textured_noted = true;
    }
    groups[key].push_back(&p);
  }
  for (const auto& [key, polygons] : groups) {
    const Polygon& first = *polygons.front();
    out << "mesh { // " << key << "\n";
    for (const Polygon* p : polygons) {
      for (const Triangle& t : triangulate_polygon(p->vertices)) {
        ++pov.triangles;
        if (p->normals.empty()) {
          out << "  triangle { " << vec(p->vertices[t[0]]) << ", " << vec(p->vertices[t[1]]) << ", "
              << vec(p->vertices[t[2]]) << " }\n";
        } else {
          out << "  smooth_triangle { ";
          for (int k = 0; k < 3; ++k)
            out << (k ? ", " : "") << vec(p->vertices[t[k]]) << ", " << vec(p->normals[t[k]]);
          out << " }\n";
        }
      }
    }
    const Material m = first.material >= 0 ? scene.materials[std::size_t(first.material)]
                                           : default_material(first.color);
    out << "  inside_vector <0, 0, 1>\n  " << texture_of(m, illumination, pov.approximations)
        << "}\n";
  }
  pov.text = out.str();
  return pov;
}

}  // namespace cgw::peers
