#include "measure/image_measure.h"

#include <algorithm>
#include <numeric>

namespace cgw {
namespace {

struct MeasureName {
  ImageMeasure measure;
  std::string_view name;
  std::string_view caption;
  std::string_view counter;      // the pane's
  std::string_view suffixes[2];  // what any family's counter ends with
};

constexpr MeasureName kNames[] = {
    {ImageMeasure::rmse, "rmse", "RMSE (sRGB 0..1)", "error/rmse", {"/rmse", "/rmse"}},
    {ImageMeasure::psnr, "psnr", "PSNR (dB)", "error/psnr_db", {"/psnr_db", "/psnr_db"}},
    {ImageMeasure::ssim, "ssim", "SSIM (luma, 1 = equal)", "error/ssim", {"/ssim", "/ssim"}},
    {ImageMeasure::max, "max", "largest error (sRGB 0..1)", "error/max", {"/max", "/max_error"}},
};

const MeasureName& entry(ImageMeasure measure) {
  for (const MeasureName& n : kNames) {
    if (n.measure == measure) return n;
  }
  return kNames[0];
}

bool ends_with(std::string_view text, std::string_view suffix) {
  return text.size() >= suffix.size() && text.substr(text.size() - suffix.size()) == suffix;
}

}  // namespace

std::string_view to_string(ImageMeasure measure) { return entry(measure).name; }

std::optional<ImageMeasure> image_measure_from_string(std::string_view name) {
  for (const MeasureName& n : kNames) {
    if (n.name == name) return n.measure;
  }
  return std::nullopt;
}

std::string image_measure_names() {
  std::string out;
  for (std::size_t k = 0; k < std::size(kNames); ++k) {
    if (k > 0) out += k + 1 == std::size(kNames) ? " or " : ", ";
    out += kNames[k].name;
  }
  return out;
}

std::string measure_caption(ImageMeasure measure) { return std::string(entry(measure).caption); }

std::string_view measure_counter(ImageMeasure measure) { return entry(measure).counter; }

bool higher_is_better(ImageMeasure measure) {
  return measure == ImageMeasure::psnr || measure == ImageMeasure::ssim;
}

double measure_value(const ImageError& error, ImageMeasure measure) {
  switch (measure) {
    case ImageMeasure::rmse:
      return error.rmse;
    case ImageMeasure::psnr:
      return error.psnr_db;
    case ImageMeasure::ssim:
      return error.ssim;
    case ImageMeasure::max:
      return error.max_error;
  }
  return error.rmse;
}

std::optional<double> measure_from_counters(const CounterSet& counters, ImageMeasure measure) {
  const MeasureName& n = entry(measure);
  if (counters.has(n.counter)) return counters.get(n.counter);
  for (const Counter& c : counters.all()) {
    for (std::string_view suffix : n.suffixes) {
      if (ends_with(c.name, suffix)) return c.value;
    }
  }
  return std::nullopt;
}

bool is_better(ImageMeasure measure, double a, double b) {
  return higher_is_better(measure) ? a > b : a < b;
}

std::vector<std::size_t> ranking(const std::vector<double>& values, ImageMeasure measure) {
  std::vector<std::size_t> order(values.size());
  std::iota(order.begin(), order.end(), std::size_t{0});
  std::stable_sort(order.begin(), order.end(), [&](std::size_t a, std::size_t b) {
    return is_better(measure, values[a], values[b]);
  });
  return order;
}

std::vector<std::size_t> speed_error_front(const std::vector<double>& times,
                                           const std::vector<double>& values,
                                           ImageMeasure measure) {
  std::vector<std::size_t> order(std::min(times.size(), values.size()));
  std::iota(order.begin(), order.end(), std::size_t{0});
  std::stable_sort(order.begin(), order.end(), [&](std::size_t a, std::size_t b) {
    if (times[a] != times[b]) return times[a] < times[b];
    return is_better(measure, values[a], values[b]);
  });
  std::vector<std::size_t> front;
  for (std::size_t k : order) {
    if (front.empty() || is_better(measure, values[k], values[front.back()])) front.push_back(k);
  }
  return front;
}

}  // namespace cgw
