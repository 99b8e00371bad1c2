// The shading family's independent peers: the scene drawn and lit again by OpenGL (Mesa
// llvmpipe through OSMesa), its colour buffer returned as the shaded frame.
//   gl-flat        fixed-function lighting, glShadeModel(GL_FLAT)
//   gl-gouraud     fixed-function lighting, GL_SMOOTH: GL's per-vertex Blinn-Phong, interpolated
//   gl-blinn-glsl  a GLSL fragment shader: per-pixel Blinn-Phong (illumination blinn only)
// They agree with `flat`, `gouraud` and `phong` where the notes' equation and GL's are the same
// equation; gl_shading_peer.cpp lists where they are not. Core stays GL-free, so the workbench
// registers them from outside, as it registers the `gl` visibility peer.
#pragma once

#include "shading/shading_method.h"

namespace cgw::gl {

ShadingInfo gl_flat_shading_info();
ShadingInfo gl_gouraud_shading_info();
ShadingInfo gl_blinn_glsl_shading_info();

// Adds the three to the shading registry (once; later calls do nothing).
void register_gl_shading_peer();

}  // namespace cgw::gl
