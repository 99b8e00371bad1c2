// Filtered transparency, the notes' second model: I = I1 + Kt Ct I2, what lies behind seen through
// a filter of colour Ct (the material's diffuse colour) and the surface's own light added.
#include "transparency/transparency_method.h"

namespace cgw {

namespace {
class Filtered final : public TransparencyBlend {
 public:
  glm::dvec3 over(const glm::dvec3& own, const glm::dvec3& kt, const glm::dvec3& filter,
                  const glm::dvec3& behind) const override {
    return own + kt * filter * behind;
  }
};
}  // namespace

TransparencyInfo filtered_transparency_info() {
  TransparencyInfo info;
  info.name = "filtered";
  info.summary =
      "I = I1 + Kt Ct I2 (Ct the surface's diffuse colour) over the layers, back to front";
  info.options = layer_options();
  info.create = [](const OptionValues& o) {
    return layer_settings("filtered", o, std::make_shared<Filtered>());
  };
  return info;
}

}  // namespace cgw
