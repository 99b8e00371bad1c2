// What people read of a texture experiment: a speed-against-error table and JSON per filter.
#pragma once

#include <nlohmann/json.hpp>
#include <ostream>

#include "measure/image_measure.h"
#include "texture/texture_experiment.h"

namespace cgw {

nlohmann::ordered_json counters_json(const CounterSet& counters);
nlohmann::ordered_json error_json(const ImageError& e);
nlohmann::ordered_json result_json(const TextureResult& r);
// One row per filter, best first by `rank_by`: its rank (a '*' where it is on the speed/error
// front: no other filter is both faster per sample and better by that measure), ns per sample,
// texel fetches per sample, memory, RMSE, PSNR, max, SSIM; then a line naming the measure.
void print_texture_table(std::ostream& out, const std::vector<TextureResult>& results,
                         const std::string& first_column = "filter",
                         ImageMeasure rank_by = kDefaultImageMeasure);

}  // namespace cgw
