// Interpolated transparency, the notes' first model: I = (1 - Kt) I1 + Kt I2.
#include "transparency/transparency_method.h"

namespace cgw {

namespace {
class Interpolated final : public TransparencyBlend {
 public:
  glm::dvec3 over(const glm::dvec3& own, const glm::dvec3& kt, const glm::dvec3&,
                  const glm::dvec3& behind) const override {
    return (1.0 - kt) * own + kt * behind;
  }
};
}  // namespace

TransparencyInfo interpolated_transparency_info() {
  TransparencyInfo info;
  info.name = "interpolated";
  info.summary = "I = (1 - Kt) I1 + Kt I2 over the layers, back to front";
  info.options = layer_options();
  info.create = [](const OptionValues& o) {
    return layer_settings("interpolated", o, std::make_shared<Interpolated>());
  };
  return info;
}

}  // namespace cgw
