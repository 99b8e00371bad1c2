// Pictures of the shadow stage for a student: a light's depth maps side by side (near light,
// far dark, nothing seen in blue), and where a method's shadows part from the reference's over
// the frame's own image greyed (acne red, leaks blue, aliasing yellow, several kinds magenta).
#pragma once

#include <vector>

#include "io/image.h"
#include "shadow/shadow_method.h"

namespace cgw {

// The maps in a row (a cube's six faces in two rows of three: +x -x +y / -y +z -z).
Image8 depth_maps_image(const std::vector<ShadowMapView>& maps);
// kind: per pixel ShadowErrorBits (ShadowComparison::kind).
Image8 shadow_error_image(const Image8& frame, const std::vector<std::uint8_t>& kind);

}  // namespace cgw
