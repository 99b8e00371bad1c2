// workbench pvs: the potentially visible sets of a scene, and how much larger they are than
// what is truly seen. From-region (a scene with cells): each cell's set, computed ahead of time,
// against ray casting from viewpoints all over the cell. From-point: the set for the camera,
// against the polygons seen in the image.
#include <iomanip>
#include <iostream>
#include <set>

#include "accel/point_pvs.h"
#include "accel/region_pvs.h"
#include "accel/visible_from.h"
#include "commands/commands.h"
#include "measure/visibility_experiment.h"
#include "report/format.h"

namespace cgw::cli {
namespace {

nlohmann::ordered_json region_table(Scene& scene, const SightSampling& sampling) {
  const RegionPvsStats stats = precompute_region_pvs(scene);
  nlohmann::ordered_json doc;
  doc["build_ms"] = stats.build_ms;
  doc["portal_sequences"] = stats.portal_sequences;
  doc["stabbing_lines_tried"] = stats.stabbing_lines_tried;
  doc["polygons_outside_cells"] = stats.polygons_outside_cells;
  std::cout << "from-region: " << scene.cells.size() << " cells, " << scene.portals.size()
            << " portals, sets built in " << format_ms(stats.build_ms) << " ms ("
            << stats.portal_sequences << " portal sequences)\n";
  std::cout << std::left << std::setw(16) << "cell" << std::right << std::setw(8) << "cells"
            << std::setw(10) << "in set" << std::setw(10) << "seen" << std::setw(10) << "set/seen"
            << "  (of " << scene.polygons.size() << " polygons)\n";
  for (std::size_t c = 0; c < scene.cells.size(); ++c) {
    const Cell& cell = scene.cells[c];
    const std::set<PolygonId> seen = visible_from_cell(scene, c, sampling);
    std::size_t missing = 0;
    for (PolygonId id : seen) {
      missing += !std::binary_search(cell.pvs_polygons.begin(), cell.pvs_polygons.end(), id);
    }
    const double ratio = seen.empty() ? 0.0
                                      : static_cast<double>(cell.pvs_polygons.size()) /
                                            static_cast<double>(seen.size());
    std::cout << std::left << std::setw(16) << cell.name << std::right << std::setw(8)
              << cell.pvs_cells.size() << std::setw(10) << cell.pvs_polygons.size() << std::setw(10)
              << seen.size() << std::setw(10) << format_value(ratio)
              << (missing > 0
                      ? "  NOT A SUPERSET: " + std::to_string(missing) + " seen outside the set"
                      : "")
              << "\n";
    nlohmann::ordered_json row;
    row["cell"] = cell.name;
    row["pvs_cells"] = cell.pvs_cells;
    row["pvs_polygons"] = cell.pvs_polygons;
    row["seen"] = seen.size();
    row["seen_outside_set"] = missing;
    doc["cells"].push_back(row);
  }
  return doc;
}

int run_pvs(const Args& args) {
  Scene scene = load_cli_scene(args);
  const SightSampling sampling{args.get_int("face-size", 64, 8, 1024),
                               args.get_int("positions", 3, 1, 16)};
  nlohmann::ordered_json doc;
  doc["scene"] = scene.source;
  doc["polygons"] = scene.polygons.size();
  if (!scene.cells.empty()) doc["region"] = region_table(scene, sampling);

  const ScreenScene screen = build_screen_scene(scene);
  const PointPvs point = compute_point_pvs(screen);
  const VisibilityExperiment e =
      run_visibility_experiment(screen, parse_visibility_choices("raycast"), {}, 1);
  std::set<PolygonId> seen(e.reference.ids.begin(), e.reference.ids.end());
  seen.erase(kBackgroundId);
  std::cout << "from-point (the camera, " << screen.width() << "x" << screen.height()
            << "): " << point.polygons.size() << " polygons in the set, " << seen.size()
            << " seen, of " << screen.polygons.size() << " in view; " << format_ms(point.build_ms)
            << " ms, " << point.nodes_occluded << " of " << point.nodes_visited
            << " kd-tree nodes and " << point.polygons_occluded << " polygons found hidden\n";
  nlohmann::ordered_json p;
  p["pvs_polygons"] = point.polygons;
  p["seen"] = seen.size();
  p["in_view"] = screen.polygons.size();
  p["build_ms"] = point.build_ms;
  p["nodes_visited"] = point.nodes_visited;
  p["nodes_occluded"] = point.nodes_occluded;
  p["polygons_occluded"] = point.polygons_occluded;
  doc["point"] = p;
  if (auto out = args.get("json")) write_json_file(*out, doc);
  return kExitOk;
}

}  // namespace

Command pvs_command() {
  return {
      {"pvs",
       "Compute a scene's potentially visible sets (per cell, ahead of time; and for the "
       "camera) and check them against what ray casting sees.",
       "--scene F [--size WxH] [--positions N] [--face-size PX] [--json pvs.json]",
       {scene_flag(),
        max_texels_flag(),
        size_flag(),
        {"positions", "N", "viewpoints per axis inside each cell for the check (default 3)"},
        {"face-size", "PX", "pixels per side of the six views from each viewpoint (default 64)"},
        {"json", "FILE", "write the sets and the check as JSON", true}}},
      run_pvs};
}

}  // namespace cgw::cli
