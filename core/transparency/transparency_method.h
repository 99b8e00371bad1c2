// The transparency family: what a pixel shows when the surfaces in front are not opaque. Each
// member is a way of combining a transparent surface's own light I1 with the light I2 from what
// lies behind it, with the surface's transmission Kt (the material's "transmission", per RGB
// channel; 0 where it has none):
//   opaque        Kt ignored: the nearest surface alone (every frame before this stage)
//   interpolated  I = (1 - Kt) I1 + Kt I2, the notes' first model: the surface lets Kt of what is
//                 behind through and shows its own light with the rest
//   filtered      I = I1 + Kt Ct I2, the notes' second: what is behind is seen through a filter
//                 of colour Ct (the material's diffuse colour Kd), the surface's own light added
// Every member also has `alpha-test` (alpha testing, cut-outs), which opaque uses alone.
// The notes write the first as I = K_t1 I1 + (1 - K_t1) I2 with K_t1 and K_t2 in one formula;
// it needs one Kt per surface — the near one's, how much of I2 it passes — and the second surface's
// own Kt matters only for what lies behind it, in the same formula applied again. Both models
// are applied over all the layers of a pixel in depth order, back to front, starting from the
// background, stopping at the first opaque surface from the front.
//
// The order the layers are found in is the option `order`, the other half of the problem:
//   a-buffer       every fragment of the pixel kept in a list and sorted by depth (Carpenter's
//                  A-buffer, per pixel): the reference
//   depth-peeling  Everitt's passes of the z-buffer, each keeping the nearest fragment behind the
//                  last pass's: exact up to `max-layers` passes, then the farther layers are lost
//   painter        the painter's algorithm's own order (Newell-Newell-Sancha, cycles split),
//                  painting with blending: exact
//   depth-sorted   whole polygons sorted by their farthest depth and blended in that order, the
//                  painter's first step without its tests: wrong where polygons overlap in depth
//                  (interpenetration, cycles)
#pragma once

#include <functional>
#include <glm/glm.hpp>
#include <memory>
#include <string>
#include <vector>

#include "common/options.h"
#include "family/registry.h"

namespace cgw {

enum class LayerOrder { a_buffer, depth_peeling, painter, depth_sorted };
std::string_view to_string(LayerOrder order);

class TransparencyBlend {
 public:
  virtual ~TransparencyBlend() = default;
  // The colour of a surface with own light `own`, transmission `kt` and filter colour `filter`
  // over `behind`.
  virtual glm::dvec3 over(const glm::dvec3& own, const glm::dvec3& kt, const glm::dvec3& filter,
                          const glm::dvec3& behind) const = 0;
};

struct TransparencySettings {
  std::shared_ptr<const TransparencyBlend> blend;  // null: opaque
  LayerOrder order = LayerOrder::a_buffer;
  int max_layers = 0;  // depth-peeling: passes; a-buffer, painter, depth-sorted: kept per pixel
  // Clamp each layer's light and each blend's result to [0, 1], as a fixed-point colour buffer
  // (GL's) does; by default the composite stays in linear float and is clamped once, on display.
  bool clamp_each = false;
  // Alpha testing: a fragment of a textured polygon whose texel alpha (level 0, the texel the
  // pixel centre falls in) is below this is discarded before any depth comparison, as if the
  // polygon had a hole there (cut-outs: leaves, fences). 0: off.
  double alpha_cutoff = 0.0;
};

struct TransparencyInfo {
  std::string name;
  std::string summary;
  bool is_reference = false;
  std::vector<OptionSpec> options = {};
  std::function<TransparencySettings(const OptionValues&)> create = {};
};

using TransparencyRegistry = Registry<TransparencyInfo>;

TransparencyInfo opaque_transparency_info();
TransparencyInfo interpolated_transparency_info();
TransparencyInfo filtered_transparency_info();

// The options interpolated and filtered share (alpha_test_option() among them).
std::vector<OptionSpec> layer_options();
OptionSpec alpha_test_option();
TransparencySettings layer_settings(const std::string& owner, const OptionValues& values,
                                    std::shared_ptr<const TransparencyBlend> blend);

// Limits: no pixel keeps more layers than this, whatever max-layers says.
inline constexpr int kMaxTransparentLayers = 256;

}  // namespace cgw
