// Nusselt's analogue (Nusselt 1928; Cohen and Wallace 1993, "Radiosity and Realistic Image
// Synthesis", chapter 4): the form factor from a differential area to a surface is the fraction of
// the unit disk under the hemisphere covered by the surface projected first onto the hemisphere,
// then straight down onto the disk. By sampling:
//   1. `samples` points stratified over the unit disk at the element's centre (Shirley and Chiu's
//      concentric map of a jittered square grid, so the strata keep equal areas),
//   2. each lifted to the hemisphere, z = sqrt(1 - x^2 - y^2): a direction distributed as
//      cos(theta) / pi, the form factor's own weight,
//   3. a ray along it through the world-space caster (accel/world_rays.h), leaving the element's
//      own patch; the patch it hits first, if it hits that patch's front, gets 1 / samples.
// Unbiased, each factor a binomial fraction: its standard error is sqrt(F (1 - F) / samples). In a
// closed scene every ray hits something (the caster is watertight), so each row sums to 1 but for
// rays that meet a patch from behind.
#include <cmath>
#include <numbers>
#include <random>

#include "accel/world_rays.h"
#include "radiosity/form_factor/form_factor_method.h"

namespace cgw {

namespace {

constexpr int kMaxSamples = 1 << 20;

// Shirley and Chiu 1997, "A low distortion map between disk and square": [0,1]^2 -> unit disk.
glm::dvec2 concentric_disk(double u, double v) {
  const double a = 2.0 * u - 1.0, b = 2.0 * v - 1.0;
  if (a == 0.0 && b == 0.0) return {0.0, 0.0};
  const double quarter = std::numbers::pi / 4.0;
  if (std::abs(a) > std::abs(b))
    return a * glm::dvec2(std::cos(quarter * b / a), std::sin(quarter * b / a));
  const double phi = 2.0 * quarter - quarter * a / b;
  return b * glm::dvec2(std::cos(phi), std::sin(phi));
}

struct Settings {
  int samples = 1024;
  std::string caster = "bvh-fast";
};

class PreparedNusselt final : public PreparedFormFactors {
 public:
  PreparedNusselt(const RadiosityMesh& mesh, const Settings& settings)
      : mesh_(mesh), settings_(settings) {
    patches_.source = mesh.source;
    for (std::size_t j = 0; j < mesh.patches.size(); ++j) {
      Polygon p;
      p.id = PolygonId(j + 1);
      p.vertices = mesh.patches[j].corners;
      p.origin = "patches[" + std::to_string(j) + "]";
      patches_.polygons.push_back(std::move(p));
    }
    caster_ = make_world_caster(settings.caster, patches_);
    side_ = std::max(1, int(std::lround(std::sqrt(double(settings.samples)))));
  }

  void row(std::size_t element, std::vector<double>& row, FormFactorCounts& counts) const override {
    const RadiosityElement& e = mesh_.elements[element];
    const RadiosityPatch& own = mesh_.patches[e.patch];
    const glm::dvec3 n = own.normal;
    const glm::dvec3 u = glm::normalize(own.corners[1] - own.corners[0]);
    const glm::dvec3 v = glm::cross(n, u);
    std::mt19937_64 random(std::uint64_t(element) * 0x9E3779B97F4A7C15ull + 1);
    std::uniform_real_distribution<double> unit(0.0, 1.0);
    const double weight = 1.0 / settings_.samples;
    WorldRayCounts ray_counts;
    for (int k = 0; k < settings_.samples; ++k) {
      // 1. and 2.
      const glm::dvec2 d = concentric_disk((k % side_ + unit(random)) / side_,
                                           ((k / side_) % side_ + unit(random)) / side_);
      const double z = std::sqrt(std::max(0.0, 1.0 - glm::dot(d, d)));
      // 3.
      WorldRay ray;
      ray.origin = e.centre;
      ray.direction = d.x * u + d.y * v + z * n;
      ray.exclude = PolygonId(e.patch + 1);
      const std::optional<WorldHit> hit = caster_->closest(ray, ray_counts);
      if (!hit) continue;
      const std::size_t j = hit->polygon - 1;
      if (glm::dot(mesh_.patches[j].normal, ray.direction) >= 0.0) continue;  // its back
      row[j] += weight;
    }
    counts.rays += ray_counts.rays;
    counts.triangle_tests += ray_counts.triangle_tests;
  }

 private:
  const RadiosityMesh& mesh_;
  Settings settings_;
  Scene patches_;
  std::unique_ptr<WorldRayCaster> caster_;
  int side_ = 32;
};

}  // namespace

FormFactorInfo nusselt_form_factor_info() {
  FormFactorInfo info;
  info.name = "nusselt";
  info.summary =
      "Nusselt's analogue by sampling: cosine-distributed rays from the element's centre, each "
      "worth 1/samples to the patch it hits first";
  info.options = {
      {"samples", "rays per element, 1 to 1048576 (a square number stratifies)", "1024", {}},
      {"caster", "the world-space ray caster", "bvh-fast", {"brute-force", "kdtree", "bvh-fast"}},
  };
  info.create = [](const OptionValues& o) {
    Settings s;
    s.samples = int(whole_number_option("nusselt", o, "samples", 1, kMaxSamples));
    s.caster = o.at("caster");
    return std::make_unique<MethodWithSettings<PreparedNusselt, Settings>>(std::move(s));
  };
  return info;
}

}  // namespace cgw
