// Google Benchmark timings of every registered texture filter: the footprints of the horizon
// scene's textured pixels, sampled in pixel order; reported per sample, with texel fetches.
// Run: build/bin/cgw_benchmarks --benchmark_filter=texture
#include <benchmark/benchmark.h>

#include <filesystem>

#include "scene/scene_loader.h"
#include "texture/registry.h"
#include "texture/texture_experiment.h"

namespace cgw {
namespace {

struct HorizonFootprints {
  TextureExperiment experiment;
  std::vector<Footprint> footprints;
};

const HorizonFootprints& horizon() {
  static const HorizonFootprints h = [] {
    HorizonFootprints out;
    const Scene scene = load_scene(std::filesystem::path(CGW_SOURCE_DIR) / "scenes" / "texture_checker_horizon.json");
    out.experiment = run_texture_experiment(scene, {}, 1, 1);
    const auto mappings = surface_mappings(scene, out.experiment.screen);
    const VisibilityFrame& v = out.experiment.visible;
    for (int j = 0; j < v.height; ++j) {
      for (int i = 0; i < v.width; ++i) {
        const PolygonId id = v.ids[v.index(i, j)];
        if (id == kBackgroundId || !mappings[id]) continue;
        if (auto f = mappings[id]->at(i + 0.5, j + 0.5)) out.footprints.push_back(*f);
      }
    }
    return out;
  }();
  return h;
}

void sample_filter(benchmark::State& state, const TextureFilterInfo* info) {
  const HorizonFootprints& h = horizon();
  const auto filter = info->create(resolve_options(info->name, info->options, {}), h.experiment.textures.front());
  std::uint64_t fetches = 0;
  for (auto _ : state) {
    SampleCounters c;
    glm::vec4 sum(0.0f);
    for (const Footprint& f : h.footprints) sum += filter->sample(f, c);
    benchmark::DoNotOptimize(sum);
    fetches = c.fetches.texels;
  }
  const auto samples = static_cast<double>(h.footprints.size());
  state.counters["samples/s"] = benchmark::Counter(samples, benchmark::Counter::kIsIterationInvariantRate);
  state.counters["fetches/sample"] = static_cast<double>(fetches) / samples;
  state.counters["memory_KiB"] = static_cast<double>(filter->memory_bytes()) / 1024.0;
}

const bool registered = [] {
  for (const TextureFilterInfo& info : TextureFilterRegistry::instance().all()) {
    benchmark::RegisterBenchmark(("texture/horizon/" + info.name).c_str(), sample_filter, &info)
        ->Unit(benchmark::kMillisecond);
  }
  return true;
}();

}  // namespace
}  // namespace cgw
