// The bench of families other than visibility's, called by `workbench bench --family NAME`.
#pragma once

#include <filesystem>
#include <vector>

#include "commands/commands.h"

namespace cgw::cli {

// --family rays: raycast-kdtree against Embree on triangle soups of the given sizes.
int run_ray_bench(const Args& args, const std::vector<std::size_t>& sizes, int width, int height,
                  int repeat, const std::filesystem::path& dir);

}  // namespace cgw::cli
