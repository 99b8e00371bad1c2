// The layers' colours combined by a transparency model, back to front from the background: the
// blending a painter (or a z-buffer drawing sorted geometry with blending on) does at each pixel.
#pragma once

#include <glm/glm.hpp>
#include <vector>

#include "scene/scene.h"
#include "transparency/layers.h"

namespace cgw {

// A polygon's transmission Kt and filter colour Ct (its material's "transmission" and diffuse
// colour; Kt = 0 without a material).
glm::dvec3 transmission_of(const Scene& scene, PolygonId id);
glm::dvec3 filter_colour_of(const Scene& scene, PolygonId id);
bool is_opaque(const Scene& scene, PolygonId id);
bool has_transparent_polygons(const Scene& scene);

// colours[L][pixel]: layer L's shaded colour (linear RGB). A null blend: every surface opaque.
std::vector<glm::vec3> composite_layers(const Scene& scene, const Layers& layers,
                                        const std::vector<const std::vector<glm::vec3>*>& colours,
                                        const TransparencyBlend* blend, bool clamp_each = false);

}  // namespace cgw
