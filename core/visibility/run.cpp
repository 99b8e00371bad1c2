#include "visibility/run.h"

#include <algorithm>
#include <chrono>
#include <optional>

#include "pipeline/backface_cull.h"

namespace cgw {

VisibilityRun run_visibility(const VisibilityAlgorithmInfo& info, const OptionValues& given,
                             const ScreenScene& scene, int repeat, Trace* trace) {
  VisibilityRun result;
  result.algorithm = info.name;
  result.label = info.name;
  result.options = resolve_options(info.name, info.options, given);
  const std::unique_ptr<VisibilityAlgorithm> algorithm = info.create(result.options);
  // Culling happens before the algorithm and outside its timing, as a pipeline stage would.
  std::optional<ScreenScene> culled;
  std::size_t culled_back = 0;
  if (cull_mode_from_string(result.options.at(cull_option().name)) == CullMode::back) {
    culled = scene;
    culled_back = cull_back_faces(*culled);
  }
  const ScreenScene& input = culled ? *culled : scene;
  std::vector<double> samples;
  algorithm->prepare(input);
  const int runs = std::max(repeat, 1);
  for (int k = 0; k < runs; ++k) {
    Trace* this_trace = k + 1 == runs ? trace : nullptr;
    const auto start = std::chrono::steady_clock::now();
    result.frame = algorithm->run(input, this_trace);
    const auto stop = std::chrono::steady_clock::now();
    samples.push_back(std::chrono::duration<double, std::milli>(stop - start).count());
  }
  result.time = summarize_times(std::move(samples));

  CounterSet shared;
  shared.set("visibility/polygons_in", static_cast<double>(scene.counts.polygons_in));
  shared.set("visibility/polygons_clipped", static_cast<double>(scene.counts.polygons_clipped));
  shared.set("visibility/polygons_outside", static_cast<double>(scene.counts.polygons_outside));
  shared.set("visibility/polygons_degenerate",
             static_cast<double>(scene.counts.polygons_degenerate));
  shared.set("visibility/polygons_culled_back", static_cast<double>(culled_back));
  const auto covered = std::count_if(result.frame.ids.begin(), result.frame.ids.end(),
                                     [](PolygonId id) { return id != kBackgroundId; });
  shared.set("visibility/pixels_covered", static_cast<double>(covered));
  for (const Counter& c : result.frame.counters.all()) shared.set(c.name, c.value);
  result.frame.counters = std::move(shared);
  return result;
}

}  // namespace cgw
