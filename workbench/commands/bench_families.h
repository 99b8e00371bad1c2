// The bench of families other than visibility's, called by `workbench bench --family NAME`.
#pragma once

#include <filesystem>
#include <vector>

#include "commands/commands.h"

namespace cgw::cli {

// --family rays: raycast-kdtree against Embree on triangle soups of the given sizes.
int run_ray_bench(const Args& args, const std::vector<std::size_t>& sizes, int width, int height,
                  int repeat, const std::filesystem::path& dir);

// --family world-rays: the kd-tree world-space caster against Embree's rtcIntersect1 and
// rtcOccluded1 on incoherent rays (bench_world_rays.cpp); --quick's sizes or the full ones.
std::vector<std::size_t> world_ray_default_sizes(bool quick);
int run_world_ray_bench(const Args& args, const std::vector<std::size_t>& sizes,
                        const std::filesystem::path& dir);

}  // namespace cgw::cli
