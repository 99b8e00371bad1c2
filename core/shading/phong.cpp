// Phong shading (Phong 1975), the notes' normal-vector interpolation:
//   1. a normal at each vertex, as for Gouraud,
//   2. the normals interpolated across the polygon (the surface buffer's weights) and
//      renormalised at each pixel,
//   3. the illumination equation at each pixel with its own normal, point and view direction.
// A highlight inside a triangle is found; the cost is one evaluation per pixel instead of per
// vertex. precision=float takes the fast path (phong_float.h): the same equation in single
// precision, vectorised, within one 8-bit step of this one.
#include "shading/phong_float.h"
#include "shading/shading_method.h"

namespace cgw {

namespace {
class Phong final : public ShadingMethod {
 public:
  Phong(int threads, bool single) : threads_(threads), single_(single) {}
  ShadedFrame shade(const ShadingContext& c) const override {
    ShadedFrame f = blank_shaded_frame(c);
    if (single_) {
      if (!float_path_supports(c.illumination_name)) {
        throw UsageError("phong:precision=float knows lambert, phong and blinn, not '" +
                         c.illumination_name + "'");
      }
      if (c.lighting.shadow)
        throw UsageError("phong:precision=float casts no shadows; use precision=double");
      shade_phong_float(c, f, threads_);
      return f;
    }
    const SurfaceBuffer& s = *c.surface;
    for_each_covered_pixel(c, f, threads_, [&](std::size_t k, int, int, BandCounts& counts) {
      light_pixel(c, f, k, s.position[k], unit_normal(s, k, counts), counts);
    });
    return f;
  }

 private:
  int threads_;
  bool single_;
};
}  // namespace

ShadingInfo phong_shading_info() {
  ShadingInfo info;
  info.name = "phong";
  info.summary = "normals interpolated and renormalised; once per pixel";
  info.options = {
      threads_option(),
      {"precision",
       "double: the readable path; float: the vectorised fast path (within one 8-bit step)",
       "double",
       {"double", "float"}}};
  info.create = [](const OptionValues& o) {
    return std::make_unique<Phong>(threads_from("phong", o), o.at("precision") == "float");
  };
  return info;
}

}  // namespace cgw
