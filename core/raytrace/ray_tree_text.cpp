#include "raytrace/ray_tree_text.h"

#include <cstdio>

namespace cgw {

namespace {
std::string num(double v) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.4g", v);
  return buf;
}
std::string colour(const glm::dvec3& c) { return num(c.x) + " " + num(c.y) + " " + num(c.z); }
std::string polygon_name(const Scene& scene, PolygonId id) {
  if (id == kBackgroundId || id > scene.polygons.size()) return "nothing";
  const Polygon& p = scene.polygons[id - 1];
  return (p.name.empty() ? p.origin : "'" + p.name + "'") + " (polygon " + std::to_string(id) + ")";
}
}  // namespace

std::string ray_node_text(const RayNode& n, const Scene& scene) {
  std::string line = std::string(to_string(n.kind));
  line += "  depth " + std::to_string(n.depth);
  if (n.kind == RayKind::shadow) {
    line += "  to light " + std::to_string(n.light) + ": ";
    line += n.end == RayEnd::light_seen
                ? (n.visible < 1.0 ? "dimmed to " + num(n.visible) : std::string("reached"))
                : "hidden";
    if (n.polygon != kBackgroundId) line += " by " + polygon_name(scene, n.polygon);
    return line;
  }
  line += "  weight " + num(n.weight);
  switch (n.end) {
    case RayEnd::by_weight:
    case RayEnd::by_depth:
      return line + "  not cast: " + std::string(to_string(n.end));
    case RayEnd::missed:
      return line + "  missed: background " + colour(n.color) + "  adds " +
             colour(n.contribution());
    default:
      break;
  }
  line += "  hit " + polygon_name(scene, n.polygon) + " at t " + num(n.t);
  if (n.n1 != n.n2) line += "  n " + num(n.n1) + " -> " + num(n.n2);
  if (n.total_internal_reflection) line += "  total internal reflection";
  line += "  local " + colour(n.local) + "  adds " + colour(n.contribution());
  return line;
}

std::vector<std::string> ray_tree_lines(const RayTree& tree, const Scene& scene, int indent) {
  std::vector<std::string> lines;
  for (const RayNode& n : tree.nodes) {
    const int depth = n.kind == RayKind::shadow ? n.depth + 1 : n.depth;
    lines.push_back(std::string(std::size_t(depth * indent), ' ') + ray_node_text(n, scene));
  }
  return lines;
}

nlohmann::ordered_json ray_tree_json(const RayTree& tree, const Scene& scene) {
  nlohmann::ordered_json doc;
  doc["pixel"] = {tree.pixel_x, tree.pixel_y};
  doc["color"] = {tree.color.x, tree.color.y, tree.color.z};
  nlohmann::ordered_json rays = nlohmann::ordered_json::array();
  for (const RayNode& n : tree.nodes) {
    nlohmann::ordered_json r;
    r["parent"] = n.parent;
    r["kind"] = to_string(n.kind);
    r["end"] = to_string(n.end);
    r["depth"] = n.depth;
    r["weight"] = n.weight;
    r["origin"] = {n.origin.x, n.origin.y, n.origin.z};
    r["direction"] = {n.direction.x, n.direction.y, n.direction.z};
    r["t"] = n.t;
    r["polygon"] = n.polygon;
    if (n.polygon != kBackgroundId && n.polygon <= scene.polygons.size())
      r["polygon_name"] = scene.polygons[n.polygon - 1].name;
    if (n.kind == RayKind::shadow) {
      r["light"] = n.light;
      r["visible"] = n.visible;
    } else {
      r["n1"] = n.n1;
      r["n2"] = n.n2;
      r["total_internal_reflection"] = n.total_internal_reflection;
      r["local"] = {n.local.x, n.local.y, n.local.z};
      r["color"] = {n.color.x, n.color.y, n.color.z};
      const glm::dvec3 adds = n.contribution();
      r["adds"] = {adds.x, adds.y, adds.z};
    }
    rays.push_back(r);
  }
  doc["rays"] = rays;
  return doc;
}

}  // namespace cgw
