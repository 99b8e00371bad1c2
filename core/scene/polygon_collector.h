// Where every polygon of a scene passes on its way in, whether written out or expanded from a
// mesh: the per-polygon checks and the polygon-count limit live here once.
//   1. vertex count (3 .. max_vertices_per_polygon), coordinates finite and in range
//   2. zero area -> dropped with a warning, counted
//   3. not planar -> error
//   4. polygon count (max_polygons), checked as polygons arrive so a huge mesh fails early
//   5. at the end: ids 1.. in arrival order, palette colours for polygons given none
#pragma once

#include <cstddef>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

#include "scene/json_reader.h"
#include "scene/scene.h"
#include "scene/scene_loader.h"

namespace cgw::scene_io {

// Zero-area drops name each polygon up to this many; beyond it one summary line keeps a
// degenerate mesh from burying the other warnings.
inline constexpr std::size_t kMaxZeroAreaWarnings = 100;

class PolygonCollector {
 public:
  PolygonCollector(const JsonReader& reader, const SceneLimits& limits,
                   std::vector<std::string>& warnings)
      : reader_(reader), limits_(limits), warnings_(warnings) {}

  // Throws unless 3 <= count <= max_vertices_per_polygon; readers call it before reading the
  // vertices so that the error names the vertex list.
  void check_vertex_count(std::size_t count, std::string_view location) const;

  // Checks `polygon` (its origin is the location in errors) and keeps it unless its area is
  // zero. Attribute arrays must be empty or match the vertex count.
  void add(Polygon polygon, bool has_color);

  void warn(std::string warning) { warnings_.push_back(std::move(warning)); }

  // Moves the kept polygons into `scene` with ids and default colours; adds the drop count.
  void finish(Scene& scene);

 private:
  const JsonReader& reader_;
  const SceneLimits& limits_;
  std::vector<std::string>& warnings_;
  std::vector<Polygon> kept_;
  std::vector<bool> has_color_;
  int dropped_zero_area_ = 0;
};

}  // namespace cgw::scene_io
