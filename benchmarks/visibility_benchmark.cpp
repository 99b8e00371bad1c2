// Google Benchmark timings of every registered visibility algorithm on the default scene and on
// triangle soups, with the counters the bench reports (fragments per second where they apply).
// Run: build/bin/cgw_benchmarks [--benchmark_filter=zbuffer]
#include <benchmark/benchmark.h>

#include <filesystem>
#include <map>

#include "common/freed_memory.h"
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
    state.counters["fragments/s"] =
        benchmark::Counter(fragments, benchmark::Counter::kIsIterationInvariantRate);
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

// The bench's soups at its image size, built on first use (a 1e6-triangle soup takes seconds).
const ScreenScene& bench_soup(std::size_t triangles, double depth_complexity) {
  static std::map<std::pair<std::size_t, double>, ScreenScene> cache;
  const auto key = std::make_pair(triangles, depth_complexity);
  auto it = cache.find(key);
  if (it == cache.end()) {
    TriangleSoupSpec spec;
    spec.triangles = triangles;
    spec.depth_complexity = depth_complexity;
    spec.pixels_per_triangle = depth_complexity > 0 ? 0.0 : 300.0;
    it = cache.emplace(key, build_screen_scene(make_triangle_soup(spec))).first;
  }
  return it->second;
}

void run_variant(benchmark::State& state, const VisibilityAlgorithmInfo* info,
                 std::map<std::string, std::string> overrides, std::size_t triangles,
                 double depth_complexity) {
  const ScreenScene& scene = bench_soup(triangles, depth_complexity);
  const OptionValues options = resolve_options(info->name, info->options, overrides);
  const auto algorithm = info->create(options);
  algorithm->prepare(scene);
  double fragments = 0;
  for (auto _ : state) {
    const VisibilityFrame frame = algorithm->run(scene, nullptr);
    fragments = frame.counters.get("visibility/fragments");
    benchmark::DoNotOptimize(frame.ids.data());
  }
  state.counters["fragments/s"] =
      benchmark::Counter(fragments, benchmark::Counter::kIsIterationInvariantRate);
}

// The z-buffer against llvmpipe at the bench's 1024x768 on its two series (`workbench bench`
// prints the same ratio): filter with --benchmark_filter=^scale/ (texture/scale/ is the texture
// loop).
void register_scale() {
  const VisibilityRegistry& registry = VisibilityRegistry::instance();
  const std::vector<std::pair<std::string, std::map<std::string, std::string>>> variants = {
      {"zbuffer", {}}, {"zbuffer", {{"threads", "2"}}}, {"gl", {}}};
  for (std::size_t n : {1000u, 10000u, 100000u, 1000000u}) {
    for (double dc : {10.0, 0.0}) {
      for (const auto& [name, overrides] : variants) {
        const std::string label = name + (overrides.empty() ? "" : ":threads=2");
        const std::string scene = "soup-" + std::to_string(n) + (dc > 0 ? "-dc10" : "-px300");
        benchmark::RegisterBenchmark(("scale/" + scene + "/" + label).c_str(), run_variant,
                                     &registry.get(name), overrides, n, dc)
            ->Unit(benchmark::kMillisecond)
            ->UseRealTime();
      }
    }
  }
}

void register_all() {
  gl::register_gl_peer();
  register_scale();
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
  cgw::keep_freed_memory_for_reuse();  // as workbench does: time the algorithms, not page faults
  benchmark::Initialize(&argc, argv);
  cgw::register_all();
  benchmark::RunSpecifiedBenchmarks();
  benchmark::Shutdown();
  return 0;
}
