// The simplest shading: each pixel takes the colour of the polygon visibility found there.
// It reads only the id buffer, so every visibility algorithm is shaded the same way.
#pragma once

#include "io/image.h"
#include "scene/scene.h"
#include "visibility/frame.h"

namespace cgw {

Image8 shade_flat(const VisibilityFrame& frame, const Scene& scene);

}  // namespace cgw
