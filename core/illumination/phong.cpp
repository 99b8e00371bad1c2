// Phong's illumination model (Phong 1975): the specular highlight falls off with the angle
// between the mirror direction R = 2 (N . L) N - L and the view direction V, as (R . V)^n.
#include "illumination/illumination_model.h"

namespace cgw {

namespace {
class PhongModel final : public IlluminationModel {
 public:
  double specular_base(const glm::dvec3& l, const glm::dvec3& n, const glm::dvec3& v,
                       IlluminationCounts&) const override {
    const glm::dvec3 r = 2.0 * glm::dot(n, l) * n - l;  // unit: L and N are
    return glm::dot(r, v);
  }
};
}  // namespace

IlluminationInfo phong_illumination_info() {
  IlluminationInfo info;
  info.name = "phong";
  info.summary = "ambient + diffuse + Phong specular (R.V)^n, R = 2(N.L)N - L";
  info.create = [](const OptionValues&) { return std::make_unique<PhongModel>(); };
  return info;
}

}  // namespace cgw
