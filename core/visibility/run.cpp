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
  const CullMode cull = *cull_mode_from_string(result.options.at(cull_option().name));
  if (cull.frustum && !scene.options.frustum_cull) {
    // Frustum culling is a pipeline stage: the screen scene is built again with it, from the
    // world scene, and the pipeline's counters and time then show what it saved.
    if (scene.world == nullptr) {
      throw AlgorithmError("cull=frustum needs the world scene the screen scene came from "
                           "(build_screen_scene of a named Scene, not of a temporary)");
    }
    culled = build_screen_scene(*scene.world, scene.width(), scene.height(), {.frustum_cull = true});
  }
  if (cull.back) {
    if (!culled) culled = scene;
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
  const PipelineCounts& pc = input.counts;
  shared.set("visibility/polygons_in", static_cast<double>(pc.polygons_in));
  shared.set("visibility/polygons_clipped", static_cast<double>(pc.polygons_clipped));
  shared.set("visibility/polygons_outside", static_cast<double>(pc.polygons_outside));
  shared.set("visibility/polygons_degenerate", static_cast<double>(pc.polygons_degenerate));
  shared.set("visibility/pipeline_ms", pc.build_ms);
  if (input.options.frustum_cull) {
    shared.set("visibility/frustum_objects_tested", static_cast<double>(pc.objects_tested));
    shared.set("visibility/frustum_objects_outside", static_cast<double>(pc.objects_outside));
    shared.set("visibility/frustum_objects_intersecting",
               static_cast<double>(pc.objects_intersecting));
    shared.set("visibility/frustum_objects_inside", static_cast<double>(pc.objects_inside));
    shared.set("visibility/frustum_plane_tests", static_cast<double>(pc.frustum_plane_tests));
    shared.set("visibility/polygons_culled_frustum",
               static_cast<double>(pc.polygons_culled_frustum));
    shared.set("visibility/polygons_clip_skipped", static_cast<double>(pc.polygons_clip_skipped));
  }
  shared.set("visibility/polygons_culled_back", static_cast<double>(culled_back));
  const auto covered = std::count_if(result.frame.ids.begin(), result.frame.ids.end(),
                                     [](PolygonId id) { return id != kBackgroundId; });
  shared.set("visibility/pixels_covered", static_cast<double>(covered));
  for (const Counter& c : result.frame.counters.all()) shared.set(c.name, c.value);
  result.frame.counters = std::move(shared);
  return result;
}

}  // namespace cgw
