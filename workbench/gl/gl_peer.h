// `gl`: the scene drawn by OpenGL (Mesa llvmpipe through OSMesa) with flat colour = polygon id
// and a depth test: an independent implementation to diff against, and to time beside ours.
#pragma once

#include "visibility/visibility_algorithm.h"

namespace cgw::gl {

VisibilityAlgorithmInfo gl_peer_info();

// Adds `gl` to the visibility registry (once; later calls do nothing). Core stays GL-free, so
// the workbench registers its peer from outside.
void register_gl_peer();

}  // namespace cgw::gl
