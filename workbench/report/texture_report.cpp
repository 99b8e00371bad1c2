#include "report/texture_report.h"

#include <algorithm>
#include <cmath>
#include <iomanip>

namespace cgw {

nlohmann::ordered_json counters_json(const CounterSet& counters) {
  nlohmann::ordered_json out = nlohmann::ordered_json::object();
  for (const Counter& c : counters.all()) out[c.name] = c.value;
  return out;
}

nlohmann::ordered_json error_json(const ImageError& e) {
  return {{"pixels", e.pixels},
          {"rmse", e.rmse},
          {"psnr_db", std::isfinite(e.psnr_db) ? nlohmann::ordered_json(e.psnr_db) : nullptr},
          {"max", e.max_error},
          {"ssim", e.ssim},
          {"within_one_8bit_step", e.within_one_step}};
}

nlohmann::ordered_json result_json(const TextureResult& r) {
  nlohmann::ordered_json j;
  j["label"] = r.choice.label;
  j["filter"] = r.choice.filter;
  j["options"] = r.choice.options;
  j["time_ms"] = {{"median", r.time.median_ms},
                  {"min", r.time.min_ms},
                  {"max", r.time.max_ms},
                  {"repeat", r.time.repeat}};
  j["ns_per_sample"] = r.ns_per_sample;
  j["error"] = error_json(r.error);
  j["error_supersampled"] = error_json(r.error_supersampled);
  if (r.error_gaussian) j["error_gaussian"] = error_json(*r.error_gaussian);
  j["counters"] = counters_json(r.frame.counters);
  return j;
}

void print_texture_table(std::ostream& out, const std::vector<TextureResult>& results,
                         const std::string& first_column, ImageMeasure rank_by) {
  std::vector<double> values, times;
  for (const TextureResult& r : results) {
    values.push_back(measure_value(r.error, rank_by));
    times.push_back(r.ns_per_sample);
  }
  const std::vector<std::size_t> order = ranking(values, rank_by);
  const std::vector<std::size_t> front = speed_error_front(times, values, rank_by);
  out << std::left << std::setw(6) << "rank" << std::setw(34) << first_column << std::right
      << std::setw(10) << "ns/sample" << std::setw(10) << "fetches" << std::setw(12) << "memory KiB"
      << std::setw(9) << "RMSE" << std::setw(9) << "PSNR" << std::setw(8) << "max" << std::setw(8)
      << "SSIM"
      << "\n";
  out << std::fixed;
  for (std::size_t k = 0; k < order.size(); ++k) {
    const TextureResult& r = results[order[k]];
    const bool on_front = std::find(front.begin(), front.end(), order[k]) != front.end();
    out << std::left << std::setw(6) << (std::to_string(k + 1) + (on_front ? " *" : ""))
        << std::setw(34) << r.choice.label << std::right << std::setprecision(1) << std::setw(10)
        << r.ns_per_sample << std::setw(10)
        << r.frame.counters.get("texture/texel_fetches_per_sample") << std::setprecision(0)
        << std::setw(12) << r.frame.counters.get("texture/memory_bytes") / 1024.0
        << std::setprecision(4) << std::setw(9) << r.error.rmse << std::setprecision(2)
        << std::setw(9) << r.error.psnr_db << std::setprecision(3) << std::setw(8)
        << r.error.max_error << std::setw(8) << r.error.ssim << "\n";
  }
  out << std::defaultfloat;
  out << "ranked by " << measure_caption(rank_by)
      << (higher_is_better(rank_by) ? ", higher is better" : ", lower is better")
      << "; * on the speed/error front (no other filter is both faster per sample and better)\n";
}

}  // namespace cgw
