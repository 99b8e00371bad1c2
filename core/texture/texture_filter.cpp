#include "texture/texture_filter.h"

#include <cmath>

#include "common/vector_clones.h"
#include "texture/mip_sampling.h"

namespace cgw {

namespace {
constexpr double kLodRange = 1000.0;  // OpenGL's default min/max LOD magnitude
}

void TextureFilter::sample_run(const FootprintRun& footprints, RunResults& out) const {
  for (std::size_t k = 0; k < footprints.size(); ++k) {
    SampleCounters c;
    const glm::vec4 texel = sample(footprints[k], c);
    out.record(k, texel, c);
  }
}

CGW_VECTOR_CLONES void sample_level_run(const TextureLevel& level, const TextureSampling& sampling,
                                        LevelLookup lookup, const FootprintRun& footprints,
                                        RunResults& out) noexcept {
  const bool fast = repeats_power_of_two(level, sampling);
  // Eight or four samples at a time (mip_sampling.h), the same numbers as the fast lookups;
  // groups out of their range, and the tail, go on below.
  std::size_t k =
      fast ? sample_level_run_lanes(level, lookup == LevelLookup::nearest, footprints, out) : 0;
  for (; k < footprints.size(); ++k) {
    SampleCounters c;
    ++c.probes;
    const glm::dvec2 uv(footprints.u[k], footprints.v[k]);
    FetchCount& fetches = c.fetches;
    glm::vec4 texel;
    if (lookup == LevelLookup::nearest) {
      texel = fast ? sample_nearest_repeat_pow2(level, uv, fetches)
                   : sample_nearest(level, sampling, uv, fetches);
    } else {
      texel = fast ? sample_bilinear_repeat_pow2(level, uv, fetches)
                   : sample_bilinear(level, sampling, uv, fetches);
    }
    out.record(k, texel, c);
  }
}

std::vector<OptionSpec> lod_option_specs() {
  return {{"lod-bias", "added to log2(rho) before clamping (OpenGL TEXTURE_LOD_BIAS)", "0", {}},
          {"min-lod", "lowest level of detail used (OpenGL TEXTURE_MIN_LOD)", "-1000", {}},
          {"max-lod", "highest level of detail used (OpenGL TEXTURE_MAX_LOD)", "1000", {}}};
}

LodOptions parse_lod_options(const std::string& owner, const OptionValues& values) {
  LodOptions o;
  o.bias = number_option(owner, values, "lod-bias", -kLodRange, kLodRange);
  o.min_lod = number_option(owner, values, "min-lod", -kLodRange, kLodRange);
  o.max_lod = number_option(owner, values, "max-lod", -kLodRange, kLodRange);
  if (o.min_lod > o.max_lod) {
    throw UsageError(owner + ": --min-lod must not exceed --max-lod");
  }
  return o;
}

}  // namespace cgw
