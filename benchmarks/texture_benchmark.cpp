// Google Benchmark timings of every registered texture filter:
//   texture/horizon/F: the footprints of the horizon scene's textured pixels, sampled in pixel
//     order; reported per sample, with texel fetches;
//   texture/scale/F: render_textured's whole per-pixel loop (footprints, filter, combine, writes)
//     on the scale bench's scene (2048² checker at 1024×768), on 1 and 2 threads, as
//     `bench --family texture --scale` times it but without its truth and peers;
//   texture/lanes/trilinear: texture/scale/trilinear with four and with eight lanes (AVX-512).
// Run: build/bin/cgw_benchmarks --benchmark_filter=texture
#include <benchmark/benchmark.h>

#include <filesystem>

#include "common/vector_clones.h"
#include "pipeline/screen_scene.h"
#include "scene/scene_loader.h"
#include "texture/mip_sampling.h"
#include "texture/registry.h"
#include "texture/texture_experiment.h"
#include "texture/texture_source.h"
#include "texture/textured_render.h"
#include "visibility/registry.h"
#include "visibility/run.h"

namespace cgw {
namespace {

struct HorizonFootprints {
  TextureExperiment experiment;
  std::vector<Footprint> footprints;
};

const HorizonFootprints& horizon() {
  static const HorizonFootprints h = [] {
    HorizonFootprints out;
    const Scene scene = load_scene(std::filesystem::path(CGW_SOURCE_DIR) / "scenes" /
                                   "texture_checker_horizon.json");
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
  const auto filter =
      info->create(resolve_options(info->name, info->options, {}), h.experiment.textures.front());
  std::uint64_t fetches = 0;
  for (auto _ : state) {
    SampleCounters c;
    glm::vec4 sum(0.0f);
    for (const Footprint& f : h.footprints) sum += filter->sample(f, c);
    benchmark::DoNotOptimize(sum);
    fetches = c.fetches.texels;
  }
  const auto samples = static_cast<double>(h.footprints.size());
  state.counters["samples/s"] =
      benchmark::Counter(samples, benchmark::Counter::kIsIterationInvariantRate);
  state.counters["fetches/sample"] = static_cast<double>(fetches) / samples;
  state.counters["memory_KiB"] = static_cast<double>(filter->memory_bytes()) / 1024.0;
}

struct ScaleSetUp {
  Scene scene;
  ScreenScene screen;
  VisibilityFrame visible;
  std::vector<Texture> textures;
};

const ScaleSetUp& scale_set_up() {
  static const ScaleSetUp s = [] {
    ScaleSetUp out;
    out.scene = load_scene(std::filesystem::path(CGW_SOURCE_DIR) / "scenes" / "bench" /
                           "texture_scale.json");
    out.screen = build_screen_scene(out.scene);
    out.visible =
        run_visibility(VisibilityRegistry::instance().get("zbuffer"), {}, out.screen).frame;
    out.textures = make_scene_textures(out.scene);
    return out;
  }();
  return s;
}

void render_scale(benchmark::State& state, const TextureFilterInfo* info) {
  const ScaleSetUp& s = scale_set_up();
  FilterChoice choice;
  choice.filter = info->name;
  choice.threads = static_cast<int>(state.range(0));
  double samples = 0;
  for (auto _ : state) {
    const TexturedFrame f = render_textured(s.scene, s.screen, s.visible, s.textures, choice);
    samples = f.counters.get("texture/samples");
    state.SetIterationTime(f.sample_ms / 1000.0);  // the loop alone, as the scale bench times it
  }
  state.counters["samples/s"] =
      benchmark::Counter(samples, benchmark::Counter::kIsIterationInvariantRate);
}

// render_scale with the mip modes' lane count set (4, or 8 where the CPU has AVX-512): the two
// vector paths of sample_mip_run side by side.
void render_scale_lanes(benchmark::State& state, const TextureFilterInfo* info) {
  const WideLanesAllowed chosen(state.range(1) == 8);
  if (vector_lanes() != state.range(1)) {
    state.SkipWithError("this CPU has no AVX-512: no eight lanes");
    return;
  }
  render_scale(state, info);
}

const bool registered = [] {
  for (const TextureFilterInfo& info : TextureFilterRegistry::instance().all()) {
    benchmark::RegisterBenchmark(("texture/horizon/" + info.name).c_str(), sample_filter, &info)
        ->Unit(benchmark::kMillisecond);
    benchmark::RegisterBenchmark(("texture/scale/" + info.name).c_str(), render_scale, &info)
        ->Unit(benchmark::kMillisecond)
        ->ArgName("threads")
        ->Arg(1)
        ->Arg(2)
        ->UseManualTime();
  }
  benchmark::RegisterBenchmark("texture/lanes/trilinear", render_scale_lanes,
                               &TextureFilterRegistry::instance().get("trilinear"))
      ->Unit(benchmark::kMillisecond)
      ->ArgNames({"threads", "lanes"})
      ->ArgsProduct({{1, 2}, {4, 8}})
      ->UseManualTime();
  return true;
}();

}  // namespace
}  // namespace cgw
