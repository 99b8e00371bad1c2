// What people read of a texture experiment: a speed-against-error table and JSON per filter.
#pragma once

#include <nlohmann/json.hpp>
#include <ostream>

#include "texture/texture_experiment.h"

namespace cgw {

nlohmann::ordered_json counters_json(const CounterSet& counters);
nlohmann::ordered_json error_json(const ImageError& e);
nlohmann::ordered_json result_json(const TextureResult& r);
// One row per filter: ns per sample, texel fetches per sample, memory, RMSE, PSNR, max, SSIM.
void print_texture_table(std::ostream& out, const std::vector<TextureResult>& results,
                         const std::string& first_column = "filter");

}  // namespace cgw
