// The texture bench's scale section as people read it: one row per filter with our samples per
// second beside llvmpipe's and OpenImageIO's, the ratios, each one's RMSE against the same truth,
// and a line per speed target saying met or not met with the numbers. Printed, and written
// as scale.json and scale.csv.
#pragma once

#include <filesystem>
#include <nlohmann/json.hpp>
#include <optional>
#include <ostream>
#include <string>
#include <vector>

#include "measure/image_error.h"
#include "measure/timing.h"

namespace cgw {

// One implementation's timed frame: median over the repeats of the sampling loop (ours, OIIO)
// or of the draw calls and glFinish (llvmpipe).
struct ScaleMeasure {
  bool ran = false;
  std::string mode;  // the peer's name for what ran, e.g. "bilinear/Trilinear"
  std::string note;  // how it was measured, when not the whole frame, or why it did not run
  std::vector<double> frame_ms;  // each timed frame, in round order (the bench's rounds)
  double samples = 0.0;          // textured pixels in the timed frame
  ImageError error;              // against the truth, over the pixels it drew
  double median_ms() const { return frame_ms.empty() ? 0.0 : summarize_times(frame_ms).median_ms; }
  double rate() const {
    const double ms = median_ms();
    return ms > 0 ? samples / (ms / 1000.0) : 0.0;
  }
};

struct ScaleRow {
  std::string label;  // our filter, as chosen
  ScaleMeasure ours, llvmpipe, oiio;
  bool oiio_matching = true;  // false: OIIO has no such filter, its aniso mode stands in
  double fetches_per_sample = 0.0;
  // Ours on the rows llvmpipe drew, when it drew only some (its anisotropic filter).
  std::optional<ImageError> ours_on_llvmpipe_rows;
};

struct ScaleRun {
  std::string scene;
  int width = 0, height = 0;
  int texture_width = 0, texture_height = 0;
  int supersample = 0;
  std::string truth_label;  // TextureExperiment::truth_label(): the closed form on a checker
  double truth_ms = 0.0;
  int threads = 0;               // ours and OIIO's
  int lanes = 0;                 // ours: samples per vector step (8 under AVX-512, else 4)
  std::string llvmpipe_threads;  // LP_NUM_THREADS as llvmpipe saw it
  std::string renderer;
  std::vector<ScaleRow> rows;
};

struct ScaleTarget {
  std::string name;
  std::optional<bool> met;  // nullopt: not measured in this run
  std::string detail;
};
// Issue 5: trilinear at least llvmpipe's trilinear rate; aniso at least twice llvmpipe's
// anisotropic rate at no more error; every filter at least ten times OIIO's matching mode.
std::vector<ScaleTarget> scale_targets(const ScaleRun& run);

void print_scale_table(std::ostream& out, const ScaleRun& run);
void print_scale_targets(std::ostream& out, const std::vector<ScaleTarget>& targets);
nlohmann::ordered_json scale_json(const ScaleRun& run, const std::vector<ScaleTarget>& targets);
// Throws std::runtime_error naming the file when it cannot be written.
void write_scale_csv(const std::filesystem::path& path, const ScaleRun& run);

}  // namespace cgw
