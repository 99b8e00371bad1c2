// The fast world-space caster, "bvh-fast": the readable kd-tree caster's answers (the same
// polygon, triangle and t, bit for bit), found in float. See world_rays_fast.cpp for how.
#pragma once

#include <memory>

#include "accel/world_rays.h"

namespace cgw {

std::unique_ptr<WorldRayCaster> make_fast_bvh_caster(const Scene& scene);

}  // namespace cgw
