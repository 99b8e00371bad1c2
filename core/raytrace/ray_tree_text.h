// A pixel's ray tree (raytrace/ray_tree.h) as `pick --raytrace` prints it and the window's
// inspector lists it: one line per ray, indented by its depth, and the same as JSON.
#pragma once

#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "raytrace/ray_tree.h"
#include "scene/scene.h"

namespace cgw {

// "refracted  depth 1  weight 0.9  hit 'glass sphere' (polygon 137) at t 1.94  1.5 -> 1  local
// 0.012 0.012 0.012  adds 0.011 0.011 0.011"; `indent` spaces per depth.
std::string ray_node_text(const RayNode& node, const Scene& scene);
std::vector<std::string> ray_tree_lines(const RayTree& tree, const Scene& scene, int indent = 2);
nlohmann::ordered_json ray_tree_json(const RayTree& tree, const Scene& scene);

}  // namespace cgw
