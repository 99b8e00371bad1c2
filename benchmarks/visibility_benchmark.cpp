// Google Benchmark timings of every registered visibility algorithm on the default scene and on
// triangle soups, with the counters the bench reports (fragments per second where they apply).
// Run: build/bin/cgw_benchmarks [--benchmark_filter=zbuffer]
#include <benchmark/benchmark.h>

#include <filesystem>
#include <map>

#include "gl/gl_peer.h"
#include "measure/triangle_soup.h"
#include "scene/scene_loader.h"
#include "visibility/registry.h"

namespace cgw {
namespace {

void run_algorithm(benchmark::State& state, const VisibilityAlgorithmInfo* info,
                   const ScreenScene* scene) {
  const OptionValues options = resolve_options(info->name, info->options, {});
  const auto algorithm = info->create(options);
  algorithm->prepare(*scene);
  double fragments = 0;
  for (auto _ : state) {
    const VisibilityFrame frame = algorithm->run(*scene, nullptr);
    fragments = frame.counters.get("visibility/fragments");
    benchmark::DoNotOptimize(frame.ids.data());
  }
  if (fragments > 0) {
    state.counters["fragments/s"] = benchmark::Counter(fragments, benchmark::Counter::kIsIterationInvariantRate);
  }
}

const ScreenScene& default_scene() {
  static const ScreenScene scene = build_screen_scene(
      load_scene(std::filesystem::path(CGW_SOURCE_DIR) / "scenes" / "default.json"));
  return scene;
}

const ScreenScene& soup(std::size_t triangles) {
  static std::map<std::size_t, ScreenScene> cache;
  auto it = cache.find(triangles);
  if (it == cache.end()) {
    TriangleSoupSpec spec;
    spec.triangles = triangles;
    spec.width = 512;
    spec.height = 384;
    it = cache.emplace(triangles, build_screen_scene(make_triangle_soup(spec))).first;
  }
  return it->second;
}

void register_all() {
  gl::register_gl_peer();
  for (const VisibilityAlgorithmInfo& info : VisibilityRegistry::instance().all()) {
    benchmark::RegisterBenchmark(("default/" + info.name).c_str(), run_algorithm, &info,
                                 &default_scene())
        ->Unit(benchmark::kMillisecond)
        ->UseRealTime();  // gl draws on llvmpipe's own threads: wall time is what compares
    if (info.name == "raycast") continue;  // brute force: seconds per frame at these sizes
    for (std::size_t n : {1000u, 10000u}) {
      benchmark::RegisterBenchmark(("soup-" + std::to_string(n) + "-dc10/" + info.name).c_str(),
                                   run_algorithm, &info, &soup(n))
          ->Unit(benchmark::kMillisecond)
          ->UseRealTime();
    }
  }
}

}  // namespace
}  // namespace cgw

int main(int argc, char** argv) {
  benchmark::Initialize(&argc, argv);
  cgw::register_all();
  benchmark::RunSpecifiedBenchmarks();
  benchmark::Shutdown();
  return 0;
}
