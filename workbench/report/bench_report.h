// The bench's results: one row per (scene, algorithm), written as JSON, CSV and an SVG plot of
// time against error, plus the fitted growth of time with scene size.
#pragma once

#include <filesystem>
#include <map>
#include <nlohmann/json.hpp>
#include <ostream>
#include <string>
#include <vector>

#include "measure/counters.h"
#include "measure/timing.h"

namespace cgw {

struct BenchRow {
  std::string scene;
  std::string series;  // "dc10" / "px300" for generated soups, "file" for scene files
  std::size_t triangles = 0;
  int width = 0, height = 0;
  std::string label;  // algorithm, or algorithm:option=value
  bool ran = false;
  std::string skipped;       // why it did not run
  double pipeline_ms = 0.0;  // the shared view pipeline for this scene
  TimingStats time;
  CounterSet counters;
  std::string reference;  // what the error is measured against
  std::uint64_t pixels_differing = 0;
  double fraction = 0.0;
};

// log(time) = a + b log(N) fitted over a series' scenes with N >= min_triangles: b per label.
std::map<std::string, double> fit_time_exponents(const std::vector<BenchRow>& rows,
                                                 const std::string& series,
                                                 std::size_t min_triangles);

nlohmann::ordered_json bench_json(const std::vector<BenchRow>& rows);
void write_bench_csv(const std::filesystem::path& path, const std::vector<BenchRow>& rows);
// `error_caption` says what the rows' `fraction` measures (the y axis).
void write_bench_svg(const std::filesystem::path& path, const std::vector<BenchRow>& rows,
                     const std::string& error_caption =
                         "error = fraction of pixels whose id differs from the reference");
void print_bench_table(std::ostream& out, const std::vector<BenchRow>& rows);

}  // namespace cgw
