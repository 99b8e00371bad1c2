// Google Benchmark timings of every colour model (core/color): one conversion is RGB -> model
// -> RGB of one colour, over a fixed set of 4096 colours spread through the 8-bit cube (a 16^3
// lattice, so every hexcone sector and the greys are visited); reported as conversions/s.
// Run: build/bin/cgw_benchmarks --benchmark_filter=color
#include <benchmark/benchmark.h>

#include <string>
#include <vector>

#include "color/color_model.h"

namespace cgw {
namespace {

constexpr int kLatticeSide = 16;
constexpr double kLatticeStep = 255.0 / (kLatticeSide - 1);  // in 8-bit codes

const std::vector<glm::dvec3>& lattice() {
  static const std::vector<glm::dvec3> colours = [] {
    std::vector<glm::dvec3> out;
    for (int r = 0; r < kLatticeSide; ++r) {
      for (int g = 0; g < kLatticeSide; ++g) {
        for (int b = 0; b < kLatticeSide; ++b)
          out.push_back(glm::dvec3(r, g, b) * kLatticeStep / 255.0);
      }
    }
    return out;
  }();
  return colours;
}

void round_trip(benchmark::State& state, const ColorModelInfo* m) {
  const std::vector<glm::dvec3>& colours = lattice();
  for (auto _ : state) {
    glm::dvec3 sum(0.0);
    for (const glm::dvec3& c : colours) sum += m->to_rgb(m->from_rgb(c));
    benchmark::DoNotOptimize(sum);
  }
  state.counters["conversions/s"] = benchmark::Counter(
      static_cast<double>(colours.size()), benchmark::Counter::kIsIterationInvariantRate);
}

const bool registered = [] {
  for (const ColorModelInfo& m : color_models()) {
    benchmark::RegisterBenchmark(("color/round_trip/" + std::string(to_string(m.model))).c_str(),
                                 round_trip, &m)
        ->Unit(benchmark::kMicrosecond);
  }
  return true;
}();

}  // namespace
}  // namespace cgw
