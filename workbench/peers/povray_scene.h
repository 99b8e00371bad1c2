// A scene written in POV-Ray 3.7's scene language, so that POV-Ray (Debian's povray) can trace
// the same polygons, lights and materials as our Whitted ray tracer and the two images can be
// compared pixel for pixel. The mapping, from POV-Ray 3.7's source (source/core/render/trace.cpp):
//   geometry   every polygon as the triangles we split it into (geometry/triangulate.h), with
//              its vertex normals as smooth_triangle; one mesh per scene surface, per mesh and
//              per material of the lone polygons, with inside_vector so that a closed one has an
//              interior (POV-Ray tracks the interiors a ray is in, as our stack of media does)
//   axes       z negated: POV-Ray is left-handed, our world right-handed
//   camera     location, look_at, sky; angle is POV-Ray's horizontal field of view
//   lights     point lights as light_source (no fading), directional ones as parallel lights
//   material   POV-Ray multiplies the ambient and emission terms by the pigment and scales them
//              and the diffuse term by the opacity 1 - transmit, but not the highlights or the
//              reflection, so pigment = Kd / (1 - Kt) (Kd at least 1e-6), ambient = Ka / Kd
//              times an ambient_light of Ia, emission = E / Kd; transmit = Kt, reflection = Kr,
//              interior ior; the highlight is phong (R . V)^n or specular (N . H)^n with
//              roughness 1/n, after the frame's illumination model
//   limits     max_trace_level = max-depth + 1 (POV-Ray counts the primary ray as a level),
//              adc_bailout = min-weight; no radiosity, no anti-aliasing
// What POV-Ray cannot say the same way is listed in `approximations` (a spot light's cone, a
// light's distance attenuation, coloured Kt or Ks, which POV-Ray takes as grey).
#pragma once

#include <string>
#include <vector>

#include "raytrace/raytrace_method.h"
#include "scene/scene.h"

namespace cgw::peers {

struct PovScene {
  std::string text;
  std::vector<std::string> approximations;  // empty: an exact translation
  std::size_t triangles = 0;
};

// `illumination`: the frame's model ("lambert", "phong", "blinn").
PovScene pov_scene(const Scene& scene, const std::string& illumination,
                   const RaytraceSettings& settings);

}  // namespace cgw::peers
