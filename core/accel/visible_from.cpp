#include "accel/visible_from.h"

#include <array>

#include "accel/screen_ray_caster.h"

namespace cgw {

std::set<PolygonId> visible_from_point(const Scene& scene, const glm::dvec3& eye,
                                       int face_resolution) {
  const std::array<glm::dvec3, 6> directions = {glm::dvec3{1, 0, 0},  {-1, 0, 0}, {0, 1, 0},
                                                glm::dvec3{0, -1, 0}, {0, 0, 1},  {0, 0, -1}};
  std::set<PolygonId> seen;
  Scene view = scene;
  view.camera.projection = Projection::perspective;
  view.camera.eye = eye;
  view.camera.fovy_deg = 90.0;
  view.camera.near = 1e-3;
  for (const glm::dvec3& d : directions) {
    view.camera.target = eye + d;
    view.camera.up = d.y != 0.0 ? glm::dvec3{0, 0, 1} : glm::dvec3{0, 1, 0};
    const ScreenScene screen = build_screen_scene(view, face_resolution, face_resolution);
    const ScreenRayCaster caster(screen);
    std::vector<std::uint32_t> mailbox(screen.polygons.size(), 0);
    std::uint32_t ray = 0;
    RayWork work;
    for (int j = 0; j < face_resolution; ++j) {
      for (int i = 0; i < face_resolution; ++i) {
        const ScreenHit hit = caster.cast(i, j, mailbox, ++ray, work);
        if (hit.id != kBackgroundId) seen.insert(hit.id);
      }
    }
  }
  return seen;
}

std::set<PolygonId> visible_from_cell(const Scene& scene, std::size_t cell_index,
                                      const SightSampling& sampling) {
  const Cell& cell = scene.cells.at(cell_index);
  std::set<PolygonId> seen;
  auto look_from = [&](const glm::dvec3& eye) {
    const std::set<PolygonId> here = visible_from_point(scene, eye, sampling.face_resolution);
    seen.insert(here.begin(), here.end());
  };
  const glm::dvec3 inset = 0.02 * (cell.hi - cell.lo);
  for (const Portal& p : scene.portals) {
    if (p.from != cell_index && p.to != cell_index) continue;
    for (double f : {0.05, 0.5, 0.95}) {
      glm::dvec3 eye = p.lo + f * (p.hi - p.lo);
      eye = glm::clamp(eye, cell.lo + inset, cell.hi - inset);  // step back into the cell
      look_from(eye);
    }
  }
  const int n = std::max(sampling.positions_per_axis, 1);
  for (int a = 0; a < n; ++a) {
    for (int b = 0; b < n; ++b) {
      for (int c = 0; c < n; ++c) {
        // Strictly inside: a grid at the centres of n equal slabs per axis.
        const glm::dvec3 f{(a + 0.5) / n, (b + 0.5) / n, (c + 0.5) / n};
        look_from(cell.lo + f * (cell.hi - cell.lo));
      }
    }
  }
  return seen;
}

}  // namespace cgw
