// Blinn's model (Blinn 1977): the specular term uses the halfway vector H = (L + V) / |L + V|,
// as (N . H)^n: no reflection vector per light, and the one OpenGL's fixed-function lighting uses.
// For the same n its highlight is wider than Phong's (the angle between N and H is about half
// the angle between R and V).
#include "illumination/illumination_model.h"

namespace cgw {

namespace {
class Blinn final : public IlluminationModel {
 public:
  double specular_base(const glm::dvec3& l, const glm::dvec3& n, const glm::dvec3& v,
                       IlluminationCounts& counts) const override {
    const glm::dvec3 h = l + v;
    const double length = glm::length(h);
    if (length == 0.0) return 0.0;  // light exactly behind the eye's direction
    ++counts.normalisations;
    return glm::dot(n, h) / length;
  }
};
}  // namespace

IlluminationInfo blinn_illumination_info() {
  IlluminationInfo info;
  info.name = "blinn";
  info.summary = "ambient + diffuse + Blinn specular (N.H)^n, H = (L + V)/|L + V| (OpenGL's)";
  info.create = [](const OptionValues&) { return std::make_unique<Blinn>(); };
  return info;
}

}  // namespace cgw
