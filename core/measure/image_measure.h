// The measures an image error is ranked by: one name each for the CLI's --rank-by, the window's
// combo box, the counters (error/rmse ...) and the captions. RMSE is the default: a pixel one
// 8-bit step off is not a pixel wrong, so counting differing pixels would rank the sharpest filter
// (nearest) first; RMSE, PSNR, SSIM and the largest error all weigh how far a pixel is off.
#pragma once

#include <cstddef>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "measure/counters.h"
#include "measure/image_error.h"

namespace cgw {

enum class ImageMeasure { rmse, psnr, ssim, max };
inline constexpr ImageMeasure kImageMeasures[] = {ImageMeasure::rmse, ImageMeasure::psnr,
                                                  ImageMeasure::ssim, ImageMeasure::max};
inline constexpr ImageMeasure kDefaultImageMeasure = ImageMeasure::rmse;

std::string_view to_string(ImageMeasure measure);  // "rmse", "psnr", "ssim", "max"
std::optional<ImageMeasure> image_measure_from_string(std::string_view name);
// "rmse, psnr, ssim or max", for usage messages.
std::string image_measure_names();
// What the value is, for an axis or a column: "RMSE (sRGB 0..1)", "PSNR (dB)" ...
std::string measure_caption(ImageMeasure measure);
// The pane counter that holds it: "error/rmse", "error/psnr_db", "error/ssim", "error/max".
std::string_view measure_counter(ImageMeasure measure);
// PSNR and SSIM grow as the image gets closer; RMSE and the largest error shrink.
bool higher_is_better(ImageMeasure measure);

double measure_value(const ImageError& error, ImageMeasure measure);
// From a counter set: the pane's counter (error/rmse ...) or a bench row's (texture/rmse,
// texture/max_error ...: any family's "/rmse", "/psnr_db", "/ssim", "/max" or "/max_error").
std::optional<double> measure_from_counters(const CounterSet& counters, ImageMeasure measure);

// a strictly better than b.
bool is_better(ImageMeasure measure, double a, double b);
// Indices from best to worst (equal values keep their order).
std::vector<std::size_t> ranking(const std::vector<double>& values, ImageMeasure measure);
// The speed/error front: indices by increasing time, each strictly better than every faster one
// (of equal times, the better only). Nothing else is both faster and more accurate.
std::vector<std::size_t> speed_error_front(const std::vector<double>& times,
                                           const std::vector<double>& values, ImageMeasure measure);

}  // namespace cgw
