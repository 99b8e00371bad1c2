// Lambert: ambient and ideal diffuse reflection only, I = Ia Ka + sum f(d) Ip Kd (L . N):
// a matte surface looks equally bright from every direction.
#include "illumination/illumination_model.h"

namespace cgw {

namespace {
class Lambert final : public IlluminationModel {
 public:
  double specular_base(const glm::dvec3&, const glm::dvec3&, const glm::dvec3&,
                       IlluminationCounts&) const override {
    return 0.0;
  }
  bool has_specular() const override { return false; }
};
}  // namespace

IlluminationInfo lambert_illumination_info() {
  IlluminationInfo info;
  info.name = "lambert";
  info.summary = "ambient + diffuse: Ia Ka + sum f(d) Ip Kd (L.N)";
  info.create = [](const OptionValues&) { return std::make_unique<Lambert>(); };
  return info;
}

}  // namespace cgw
