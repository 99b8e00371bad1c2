// The "cells" and "portals" sections: a scene divided into rooms and doorways for from-region
// visibility.
//   "cells":   [{"name": "hall", "min": [x, y, z], "max": [x, y, z]}, ...]
//   "portals": [{"between": ["hall", "kitchen"], "min": [x, y, z], "max": [x, y, z]}, ...]
// A portal is an opening in the wall the two cells share: flat in x or in z, on both cells'
// boundary, inside their common face.
#include <array>
#include <string_view>

#include "scene/scene_sections.h"

namespace cgw::scene_io {
namespace {

constexpr std::string_view kName = "name", kMin = "min", kMax = "max", kBetween = "between";
constexpr std::array<std::string_view, 3> kCellKeys = {kName, kMin, kMax};
constexpr std::array<std::string_view, 3> kPortalKeys = {kBetween, kMin, kMax};
constexpr std::size_t kMaxCells = 4096;
constexpr std::size_t kMaxPortals = 16384;

std::pair<glm::dvec3, glm::dvec3> read_box(const JsonReader& reader, const Json& object,
                                           const std::string& path) {
  const Json* lo = find_member(object, kMin);
  const Json* hi = find_member(object, kMax);
  if (lo == nullptr || hi == nullptr)
    reader.fail(path, "needs \"min\" and \"max\" corners [x, y, z]");
  return {reader.point(*lo, key_path(path, kMin)), reader.point(*hi, key_path(path, kMax))};
}

bool interiors_overlap(const Cell& a, const Cell& b) {
  for (int k = 0; k < 3; ++k) {
    if (!(a.lo[k] < b.hi[k] && b.lo[k] < a.hi[k])) return false;
  }
  return true;
}

}  // namespace

std::vector<Cell> read_cells(const JsonReader& reader, const Json& value) {
  const std::string section = "cells";
  reader.expect_array(value, section, "cell objects {\"name\", \"min\", \"max\"}");
  if (value.size() > kMaxCells) {
    reader.fail(section, "has " + std::to_string(value.size()) + " cells; the limit is " +
                             std::to_string(kMaxCells));
  }
  std::vector<Cell> cells;
  for (std::size_t c = 0; c < value.size(); ++c) {
    const std::string path = index_path(section, c);
    reader.expect_object(value[c], path, kCellKeys);
    const Json* name = find_member(value[c], kName);
    if (name == nullptr) reader.fail(path, "missing required key \"name\"");
    Cell cell;
    cell.name = reader.string(*name, key_path(path, kName));
    std::tie(cell.lo, cell.hi) = read_box(reader, value[c], path);
    if (!(cell.lo.x < cell.hi.x && cell.lo.y < cell.hi.y && cell.lo.z < cell.hi.z)) {
      reader.fail(path, "\"min\" must be below \"max\" in x, y and z");
    }
    for (const Cell& other : cells) {
      if (other.name == cell.name)
        reader.fail(key_path(path, kName), "a second cell named \"" + cell.name + "\"");
      if (interiors_overlap(other, cell)) {
        reader.fail(path, "overlaps cell \"" + other.name + "\"; cells may share walls, not space");
      }
    }
    cells.push_back(cell);
  }
  return cells;
}

std::vector<Portal> read_portals(const JsonReader& reader, const Json& value,
                                 const std::vector<Cell>& cells) {
  const std::string section = "portals";
  reader.expect_array(value, section, "portal objects {\"between\", \"min\", \"max\"}");
  if (value.size() > kMaxPortals) {
    reader.fail(section, "has " + std::to_string(value.size()) + " portals; the limit is " +
                             std::to_string(kMaxPortals));
  }
  std::vector<Portal> portals;
  for (std::size_t p = 0; p < value.size(); ++p) {
    const std::string path = index_path(section, p);
    reader.expect_object(value[p], path, kPortalKeys);
    const Json* between = find_member(value[p], kBetween);
    const std::string between_path = key_path(path, kBetween);
    if (between == nullptr) reader.fail(path, "missing required key \"between\": [cell, cell]");
    if (!between->is_array() || between->size() != 2) {
      reader.fail(between_path, "expected the names of two cells, got " + describe(*between));
    }
    Portal portal;
    portal.origin = path;
    std::array<std::size_t, 2> ends{};
    for (std::size_t e = 0; e < 2; ++e) {
      const std::string name = reader.string((*between)[e], index_path(between_path, e));
      std::size_t found = cells.size();
      for (std::size_t c = 0; c < cells.size(); ++c) {
        if (cells[c].name == name) found = c;
      }
      if (found == cells.size())
        reader.fail(index_path(between_path, e), "no cell is named \"" + name + "\"");
      ends[e] = found;
    }
    if (ends[0] == ends[1]) reader.fail(between_path, "a portal joins two different cells");
    portal.from = ends[0];
    portal.to = ends[1];
    std::tie(portal.lo, portal.hi) = read_box(reader, value[p], path);
    const Cell& a = cells[portal.from];
    const Cell& b = cells[portal.to];
    // The shared wall: an axis (x or z) where one cell ends where the other begins.
    int wall = -1;
    for (int k : {0, 2}) {
      if (a.hi[k] == b.lo[k] || b.hi[k] == a.lo[k]) wall = k;
    }
    const double at = wall < 0 ? 0.0 : (a.hi[wall] == b.lo[wall] ? a.hi[wall] : a.lo[wall]);
    bool inside_wall = wall >= 0 && portal.lo[wall] == at && portal.hi[wall] == at;
    for (int k = 0; k < 3 && inside_wall; ++k) {
      if (k == wall) continue;
      const double lo = std::max(a.lo[k], b.lo[k]), hi = std::min(a.hi[k], b.hi[k]);
      inside_wall = lo <= portal.lo[k] && portal.lo[k] < portal.hi[k] && portal.hi[k] <= hi;
    }
    if (!inside_wall) {
      reader.fail(path, "must be a rectangle in the wall that cells \"" + a.name + "\" and \"" +
                            b.name + "\" share (flat in x or z at the wall, within both cells)");
    }
    portals.push_back(portal);
  }
  return portals;
}

}  // namespace cgw::scene_io
