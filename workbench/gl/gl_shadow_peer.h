// The shadow family's independent peer: OpenGL's own shadow map (Mesa llvmpipe through OSMesa).
// Registered from outside core, as the GL shading peers are.
#pragma once

#include "shadow/shadow_method.h"

namespace cgw::gl {

ShadowInfo gl_shadow_map_info();
// Adds gl-shadow-map to the shadow registry (once; later calls do nothing).
void register_gl_shadow_peer();

}  // namespace cgw::gl
