// The illumination family: what light a surface point sends to the eye (the notes' equation,
// per RGB channel, any number of coloured lights):
//   I = E + Ia Ka + sum_i f(d_i) S_i Ip_i [ Kd (L_i . N) + Ks spec_i^n ],   spec only where L_i . N
//   > 0
// with the attenuation f(d) = min(1 / (c0 + c1 d + c2 d^2), 1) (times a spot light's cone,
// light_terms.h) and the shadow factor S_i (shadow_factor.h; 1 without a shadow stage). The models
// differ only in spec_i: none (lambert), R . V (phong), N . H (blinn).
// Every method of the shading family calls one of them; which points and which normals it is
// asked about is the shading method's business.
#pragma once

#include <cstdint>
#include <functional>
#include <glm/glm.hpp>
#include <memory>
#include <string>
#include <vector>

#include "common/options.h"
#include "family/registry.h"
#include "illumination/shadow_factor.h"
#include "scene/scene.h"

namespace cgw {

// The lights a frame is lit by (the scene's, or the headlight of a scene without any).
struct Lighting {
  std::vector<Light> lights;
  glm::dvec3 ambient{0.2};               // Ia
  const ShadowFactor* shadow = nullptr;  // S_i; null: every light reaches every point it faces
};
// A scene without "lights" is lit by one white directional light from the eye (a headlight),
// so that every scene can be shaded; its "ambient" (default 0.2) is used either way.
Lighting scene_lighting(const Scene& scene);

// The terms of a material the equation reads (a texel may have replaced Ka and Kd).
struct Reflectance {
  glm::dvec3 ka{0.0}, kd{0.0}, ks{0.0}, emission{0.0};
  double exponent = 1.0;
};
Reflectance reflectance_of(const Material& m);

// What one evaluation is asked: a surface point, its unit normal facing the eye, the unit vector
// to the eye, and the reflectance there.
struct SurfacePointInput {
  glm::dvec3 position{0.0};
  glm::dvec3 normal{0.0, 0.0, 1.0};
  glm::dvec3 to_eye{0.0, 0.0, 1.0};
  Reflectance reflectance;
  PolygonId polygon = kBackgroundId;  // the polygon the point lies on (for S_i)
};

// Plain integers, counted as the work happens and published as illumination/... counters.
struct IlluminationCounts {
  std::uint64_t evaluations = 0;     // calls of the illumination equation
  std::uint64_t light_terms = 0;     // lights that reached the point (L . N > 0, inside the cone)
  std::uint64_t normalisations = 0;  // unit vectors made (L, H, R ...)
  std::uint64_t pow_calls = 0;       // specular powers taken
  ShadowCounts shadow;               // what asking S_i cost
  IlluminationCounts& operator+=(const IlluminationCounts& o) {
    evaluations += o.evaluations, light_terms += o.light_terms;
    normalisations += o.normalisations, pow_calls += o.pow_calls;
    shadow += o.shadow;
    return *this;
  }
};

struct Illuminated {
  glm::dvec3 color{0.0};  // linear RGB, not clamped
  int lights = 0;         // lights that reached the point (in shadow: not counted)
};

class IlluminationModel {
 public:
  virtual ~IlluminationModel() = default;
  // The specular term's base for one light (L, N, V unit), before the power n.
  virtual double specular_base(const glm::dvec3& to_light, const glm::dvec3& normal,
                               const glm::dvec3& to_eye, IlluminationCounts& counts) const = 0;
  virtual bool has_specular() const { return true; }
  // The whole equation; the same for every model but for specular_base().
  Illuminated evaluate(const SurfacePointInput& in, const Lighting& lighting,
                       IlluminationCounts& counts) const;
};

struct IlluminationInfo {
  std::string name;
  std::string summary;
  bool is_reference = false;
  std::vector<OptionSpec> options = {};
  std::function<std::unique_ptr<IlluminationModel>(const OptionValues&)> create = {};
};

using IlluminationRegistry = Registry<IlluminationInfo>;

IlluminationInfo lambert_illumination_info();
IlluminationInfo phong_illumination_info();
IlluminationInfo blinn_illumination_info();

}  // namespace cgw
