// The shading family's reference: what the illumination model gives for the true surface.
//   1. the eye ray through the pixel centre, in world space, in double precision,
//   2. where the polygon seen there tessellates an analytic surface (scene "surfaces"): the
//      ray's exact hit on that surface, by Newton's method from the polygon's hit
//      (geometry/analytic_surface.h), and the surface's exact normal there; near the silhouette,
//      where the ray passes the true surface by, the surface point closest to the polygon's hit,
//   3. elsewhere (a polygon is its own exact surface) the point on the polygon and its
//      interpolated, renormalised normal, as phong does,
//   4. the illumination equation at that point.
// The error of flat, Gouraud and Phong shading against this is what tessellation and
// interpolation cost.
#include "geometry/analytic_surface.h"
#include "shading/shading_method.h"

namespace cgw {

namespace {
// How far from the polygon's hit Newton's answer may land and still count as the same surface
// point, in multiples of the tessellation's largest gap.
constexpr double kHitSlack = 4.0;

class Exact final : public ShadingMethod {
 public:
  explicit Exact(int threads) : threads_(threads) {}
  ShadedFrame shade(const ShadingContext& c) const override {
    ShadedFrame f = blank_shaded_frame(c);
    const SurfaceBuffer& s = *c.surface;
    const glm::dmat4 eye_to_world = glm::inverse(c.screen.view.view);
    std::vector<double> gap(c.scene.surfaces.size());
    for (std::size_t i = 0; i < gap.size(); ++i)
      gap[i] = kHitSlack * tessellation_gap(c.scene.surfaces[i]);
    for_each_covered_pixel(c, f, threads_, [&](std::size_t k, int i, int j, BandCounts& counts) {
      const Polygon& p = c.scene.polygons[c.visible.ids[k] - 1];
      if (p.surface < 0)
        return light_pixel(c, f, k, s.position[k], unit_normal(s, k, counts), counts);
      // 1-2. The eye ray, in world space, and its exact hit near the polygon's.
      const AnalyticSurface& a = c.scene.surfaces[std::size_t(p.surface)];
      const EyeRay eye = eye_ray_through(c.screen.view, i + 0.5, j + 0.5);
      const glm::dvec3 o = glm::dvec3(eye_to_world * glm::dvec4(eye.origin, 1.0));
      const glm::dvec3 d = glm::dvec3(eye_to_world * glm::dvec4(eye.direction, 0.0));
      const double t0 = glm::dot(s.position[k] - o, d) / glm::dot(d, d);
      glm::dvec3 point;
      if (const auto t = exact_hit(a, o, d, t0, gap[std::size_t(p.surface)])) {
        point = o + *t * d;
        ++counts.exact_hits;
      } else {
        point = closest_surface_point(a, s.position[k]);
        ++counts.exact_fallbacks;
      }
      // 4. Lit with the surface's exact normal, turned towards the eye.
      glm::dvec3 normal = surface_normal(a, point);
      if (glm::dot(normal, toward_eye(c.scene.camera, point)) < 0) normal = -normal;
      light_pixel(c, f, k, point, normal, counts);
    });
    return f;
  }

 private:
  int threads_;
};
}  // namespace

ShadingInfo exact_shading_info() {
  ShadingInfo info;
  info.name = "exact";
  info.summary =
      "reference: per pixel in double at the exact hit on the analytic surface, its exact normal";
  info.is_reference = true;
  info.options = {threads_option()};
  info.create = [](const OptionValues& o) {
    return std::make_unique<Exact>(threads_from("exact", o));
  };
  return info;
}

}  // namespace cgw
