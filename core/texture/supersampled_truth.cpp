#include "texture/supersampled_truth.h"

#include <chrono>

#include "common/cancel.h"
#include "common/options.h"
#include "texture/gaussian_weight.h"

namespace cgw {

TexturedFrame supersampled_truth(const Scene& scene, const ScreenScene& screen,
                                 const VisibilityFrame& visible,
                                 const std::vector<Texture>& textures,
                                 const TruthOptions& options) {
  const int per_axis = options.per_axis;
  if (per_axis < 1 || per_axis > kMaxSupersample) {
    throw UsageError("supersample: " + std::to_string(per_axis) +
                     " sub-samples per axis; expected 1 to " + std::to_string(kMaxSupersample));
  }
  const bool gaussian = options.weight == TruthWeight::gaussian;
  TexturedFrame f = blank_textured_frame(scene, visible);
  const auto mappings = surface_mappings(scene, screen);
  const auto t_start = std::chrono::steady_clock::now();
  std::uint64_t fetches = 0, samples = 0;
  for (int j = 0; j < f.height; ++j) {
    throw_if_cancelled();
    for (int i = 0; i < f.width; ++i) {
      const std::size_t k = f.index(i, j);
      const PolygonId id = visible.ids[k];
      if (id == kBackgroundId || !mappings[id] || !mappings[id]->at(i + 0.5, j + 0.5)) continue;
      const Polygon& p = scene.polygons[id - 1];
      const Texture& t = textures[static_cast<std::size_t>(p.texture)];
      FetchCount count;
      glm::dvec4 sum(0.0);
      double used = 0;
      for (int b = 0; b < per_axis; ++b) {
        for (int a = 0; a < per_axis; ++a) {
          // Offsets from the pixel centre, in pixels: the square's strata, or the 2 x 2 square
          // around the centre holding the Gaussian's disc.
          const double dx = gaussian ? 2 * (a + 0.5) / per_axis - 1 : (a + 0.5) / per_axis - 0.5;
          const double dy = gaussian ? 2 * (b + 0.5) / per_axis - 1 : (b + 0.5) / per_axis - 0.5;
          const double weight =
              gaussian ? gaussian_pixel_weight(dx * dx + dy * dy, options.gaussian_alpha) : 1.0;
          if (weight <= 0) continue;
          const auto uv = mappings[id]->uv_at(i + 0.5 + dx, j + 0.5 + dy);
          if (!uv) continue;
          const glm::vec4 texel = options.reconstruction == TruthReconstruction::nearest
                                      ? sample_nearest(t.base(), t.sampling, *uv, count)
                                      : sample_bilinear(t.base(), t.sampling, *uv, count);
          sum += weight * glm::dvec4(texel);
          used += weight;
        }
      }
      if (used == 0) continue;
      f.color[k] = combine(p.texture_combine, p.color, glm::vec4(sum / used));
      f.textured[k] = 1;
      f.fetches[k] = static_cast<std::uint32_t>(count.texels);
      fetches += count.texels;
      ++samples;
    }
  }
  f.sample_ms =
      std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t_start).count();
  f.counters.set("texture/samples", static_cast<double>(samples));
  f.counters.set("texture/texel_fetches", static_cast<double>(fetches));
  f.counters.set("texture/supersample_per_axis", per_axis);
  return f;
}

}  // namespace cgw
