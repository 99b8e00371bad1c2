#include "visibility/run.h"

#include <algorithm>
#include <chrono>
#include <optional>
#include <stdexcept>

#include "accel/point_pvs.h"
#include "accel/region_pvs.h"
#include "common/options.h"
#include "pipeline/backface_cull.h"
#include "pipeline/depth_complexity.h"

namespace cgw {
namespace {

void keep_only(ScreenScene& scene, const std::vector<PolygonId>& sorted_ids) {
  std::erase_if(scene.polygons, [&](const ScreenPolygon& p) {
    return !std::binary_search(sorted_ids.begin(), sorted_ids.end(), p.id);
  });
}

// The camera's cell indexes its precomputed set; a camera in no cell culls nothing.
CounterSet cull_to_region_pvs(ScreenScene& scene) {
  if (scene.world == nullptr || scene.world->cells.empty()) {
    throw UsageError(
        "cull=region-pvs needs a scene divided into cells and portals (see "
        "scenes/rooms.json and docs/acceleration.md)");
  }
  const Scene& world = *scene.world;
  CounterSet c;
  const std::size_t before = scene.polygons.size();
  const std::optional<std::size_t> cell = cell_containing(world, world.camera.eye);
  c.set("visibility/pvs_cell", cell ? static_cast<double>(*cell) : -1.0);
  if (cell) {
    const Cell& home = world.cells[*cell];
    if (home.pvs_polygons.empty() && !world.polygons.empty()) {
      throw std::logic_error(
          "cull=region-pvs: the cells' visible sets were not computed "
          "(precompute_region_pvs)");
    }
    keep_only(scene, home.pvs_polygons);
    c.set("visibility/pvs_cells", static_cast<double>(home.pvs_cells.size()));
  }
  c.set("visibility/pvs_polygons", static_cast<double>(scene.polygons.size()));
  c.set("visibility/polygons_culled_pvs", static_cast<double>(before - scene.polygons.size()));
  return c;
}

CounterSet cull_to_point_pvs(ScreenScene& scene) {
  const PointPvs pvs = compute_point_pvs(scene);
  const std::size_t before = scene.polygons.size();
  keep_only(scene, pvs.polygons);
  CounterSet c;
  c.set("visibility/pvs_ms", pvs.build_ms);
  c.set("visibility/pvs_polygons", static_cast<double>(scene.polygons.size()));
  c.set("visibility/polygons_culled_pvs", static_cast<double>(before - scene.polygons.size()));
  c.set("visibility/pvs_nodes_visited", static_cast<double>(pvs.nodes_visited));
  c.set("visibility/pvs_nodes_occluded", static_cast<double>(pvs.nodes_occluded));
  c.set("visibility/pvs_polygons_occluded", static_cast<double>(pvs.polygons_occluded));
  c.set("visibility/pvs_occlusion_samples", static_cast<double>(pvs.occlusion_samples));
  return c;
}

}  // namespace

PreparedVisibility::PreparedVisibility(const VisibilityAlgorithmInfo& info,
                                       const OptionValues& given, const ScreenScene& scene,
                                       const std::string& cull_stage) {
  result_.algorithm = info.name;
  result_.label = info.name;
  OptionValues own = given;
  const std::string written = take_cull_stage(own);
  result_.cull = cull_stage == "none" ? written : checked_cull_stage(cull_stage);
  result_.options = resolve_options(info.name, info.options, own);
  count_depth_complexity_ = !info.counts_depth_complexity;
  algorithm_ = info.create(result_.options);
  // Culling happens before the algorithm and outside its timing, as a pipeline stage would.
  const CullMode cull = *cull_mode_from_string(result_.cull);
  if (cull.frustum && !scene.options.frustum_cull) {
    // Frustum culling is a pipeline stage: the screen scene is built again with it, from the
    // world scene, and the pipeline's counters and time then show what it saved.
    if (scene.world == nullptr) {
      throw std::logic_error(
          "cull=frustum needs the world scene the screen scene came from "
          "(build_screen_scene of a named Scene, not of a temporary)");
    }
    culled_ =
        build_screen_scene(*scene.world, scene.width(), scene.height(), {.frustum_cull = true});
  }
  if (cull.back) {
    if (!culled_) culled_ = scene;
    culled_back_ = cull_back_faces(*culled_);
  }
  if (cull.region_pvs || cull.point_pvs) {
    if (!culled_) culled_ = scene;
    pvs_counters_ = cull.region_pvs ? cull_to_region_pvs(*culled_) : cull_to_point_pvs(*culled_);
  }
  input_ = culled_ ? &*culled_ : &scene;
  algorithm_->prepare(*input_);
}

double PreparedVisibility::run_once(Trace* trace) {
  const auto start = std::chrono::steady_clock::now();
  result_.frame = algorithm_->run(*input_, trace);
  const auto stop = std::chrono::steady_clock::now();
  samples_.push_back(std::chrono::duration<double, std::milli>(stop - start).count());
  return samples_.back();
}

VisibilityRun PreparedVisibility::finish() {
  VisibilityRun result = std::move(result_);
  result.time = summarize_times(std::move(samples_));
  if (count_depth_complexity_ && !result.frame.ids.empty()) {
    result.frame.depth_complexity = count_depth_complexity(*input_);
  }
  CounterSet shared;
  const PipelineCounts& pc = input_->counts;
  shared.set("visibility/polygons_in", static_cast<double>(pc.polygons_in));
  shared.set("visibility/polygons_clipped", static_cast<double>(pc.polygons_clipped));
  shared.set("visibility/polygons_outside", static_cast<double>(pc.polygons_outside));
  shared.set("visibility/polygons_degenerate", static_cast<double>(pc.polygons_degenerate));
  shared.set("visibility/pipeline_ms", pc.build_ms);
  if (input_->options.frustum_cull) {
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
  shared.set("visibility/polygons_culled_back", static_cast<double>(culled_back_));
  const auto covered = std::count_if(result.frame.ids.begin(), result.frame.ids.end(),
                                     [](PolygonId id) { return id != kBackgroundId; });
  shared.set("visibility/pixels_covered", static_cast<double>(covered));
  for (const Counter& c : pvs_counters_.all()) shared.set(c.name, c.value);
  for (const Counter& c : result.frame.counters.all()) shared.set(c.name, c.value);
  result.frame.counters = std::move(shared);
  return result;
}

VisibilityRun run_visibility(const VisibilityAlgorithmInfo& info, const OptionValues& given,
                             const ScreenScene& scene, int repeat, Trace* trace,
                             const std::string& cull) {
  PreparedVisibility prepared(info, given, scene, cull);
  const int runs = std::max(repeat, 1);
  for (int k = 0; k < runs; ++k) prepared.run_once(k + 1 == runs ? trace : nullptr);
  return prepared.finish();
}

}  // namespace cgw
