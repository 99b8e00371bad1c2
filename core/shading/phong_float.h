// The fast path of per-pixel shading (phong:precision=float): the same equation as the readable
// IlluminationModel::evaluate() (illumination/illumination_model.cpp) for the lambert, phong and
// blinn models, in single precision, a row at a time and one light at a time over the row's
// pixels, so that the compiler vectorises it (common/vector_clones.h). Positions are taken
// relative to the eye before they become floats, so a scene far from the origin loses nothing.
// Held to the double-precision path within one 8-bit step by tests/shading_fast_path_test.cpp.
#pragma once

#include "shading/shading_method.h"

namespace cgw {

// Whether the fast path knows the model ("lambert", "phong", "blinn").
bool float_path_supports(const std::string& illumination);

// Fills f.color, f.lights and the counts as the double path does, for every covered pixel.
void shade_phong_float(const ShadingContext& c, ShadedFrame& f, int threads);

}  // namespace cgw
