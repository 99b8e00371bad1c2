// workbench pick: what is under one pixel, found by the kd-tree ray caster the GUI uses too.
// Two different counts: the polygons whose area contains the pixel centre (the depth complexity,
// every one of them), and the tree's work for the one ray: nodes visited, polygons tested, and
// how many of those contain the centre (fewer, as the walk stops at the nearest). With a ray
// tracer (--raytrace), the pixel's tree of rays: each ray's kind, depth, weight, hit and what it
// adds to the pixel.
#include <iostream>

#include "accel/screen_ray_caster.h"
#include "commands/commands.h"
#include "commands/recipe_args.h"
#include "frame/render_frame.h"
#include "raytrace/ray_tree_text.h"
#include "report/format.h"

namespace cgw::cli {
namespace {

std::pair<int, int> parse_pixel(const std::string& text, int width, int height) {
  const std::vector<std::string> parts = split_list(text);
  auto bad = [&] {
    return UsageError("--pixel " + text + ": expected X,Y with 0 <= X < " + std::to_string(width) +
                      " and 0 <= Y < " + std::to_string(height) + " (row 0 at the top)");
  };
  if (parts.size() != 2) throw bad();
  const int x = static_cast<int>(parse_whole_number(parts[0], "--pixel X", 0, width - 1));
  const int y = static_cast<int>(parse_whole_number(parts[1], "--pixel Y", 0, height - 1));
  return {x, y};
}

int run_pick(const Args& args) {
  const Scene scene = load_cli_scene(args);
  const ScreenScene screen = build_screen_scene(scene);
  const auto [x, y] = parse_pixel(args.require("pixel"), screen.width(), screen.height());
  const ScreenRayCaster caster(screen);
  const PickResult p = pick(caster, x, y);
  nlohmann::ordered_json doc;
  doc["scene"] = scene.source;
  doc["pixel"] = {x, y};
  doc["id"] = p.hit.id;
  if (p.hit.id != kBackgroundId) {
    const Polygon& poly = scene.polygons[p.hit.id - 1];
    doc["name"] = poly.name;
    doc["origin"] = poly.origin;
    doc["point"] = {p.world_point.x, p.world_point.y, p.world_point.z};
    doc["distance"] = p.distance;
    doc["eye_depth"] = p.hit.eye_depth;
  }
  doc["polygons_containing_centre"] = p.polygons_containing_centre;
  doc["kdtree_nodes_visited"] = p.work.nodes_visited;
  doc["kdtree_polygons_tested"] = p.work.primitives_tested;
  doc["kdtree_tested_containing_centre"] = p.hit.hits;
  // With a ray tracer: the pixel's tree of rays.
  std::optional<RayTree> tree;
  if (args.has("raytrace")) {
    const Recipe recipe = recipe_from_args(args);
    const Frame frame = render_frame(scene, screen, recipe);
    tree = ray_tree_at(scene, screen, frame, x, y);
    doc["ray_tree"] = ray_tree_json(*tree, scene);
  }
  if (args.has("json")) {
    std::cout << doc.dump(2) << "\n";
    return kExitOk;
  }
  std::cout << "pixel " << x << "," << y << ": ";
  if (p.hit.id == kBackgroundId) {
    std::cout << "background";
  } else {
    std::cout << "polygon " << p.hit.id;
    if (!doc["name"].get<std::string>().empty())
      std::cout << " \"" << doc["name"].get<std::string>() << "\"";
    std::cout << " (" << doc["origin"].get<std::string>() << ") at ("
              << format_value(p.world_point.x) << ", " << format_value(p.world_point.y) << ", "
              << format_value(p.world_point.z) << "), distance " << format_value(p.distance);
  }
  std::cout << "; " << p.polygons_containing_centre
            << " polygon(s) contain the pixel centre (depth complexity); the kd-tree ray visited "
            << p.work.nodes_visited << " node(s) and tested " << p.work.primitives_tested
            << " polygon(s), " << p.hit.hits << " of them containing the centre\n";
  if (tree) {
    std::cout << "ray tree (" << args.get("raytrace").value_or("") << "): pixel colour "
              << format_value(tree->color.x) << " " << format_value(tree->color.y) << " "
              << format_value(tree->color.z) << ", " << tree->nodes.size() << " rays\n";
    for (const std::string& line : ray_tree_lines(*tree, scene)) std::cout << "  " << line << "\n";
  }
  return kExitOk;
}

}  // namespace

Command pick_command() {
  Command c{{"pick",
             "Print the polygon under a pixel (its id, the world point and its distance from the "
             "eye), found by kd-tree ray casting; how many polygons contain the pixel centre; and "
             "the kd-tree ray's work (nodes visited, polygons tested, those of them containing the "
             "centre).",
             "--scene F --pixel X,Y [--size WxH] [--json] [--raytrace whitted[:options] (the "
             "pixel's ray tree) with the frame's other stages]",
             {scene_flag(),
              max_texels_flag(),
              size_flag(),
              {"pixel", "X,Y", "the pixel, column X and row Y (row 0 at the top)"},
              {"json", "", "print the answer as JSON"}}},
            run_pick};
  for (const FlagSpec& f : stage_flags(true)) c.spec.flags.push_back(f);
  return c;
}

}  // namespace cgw::cli
