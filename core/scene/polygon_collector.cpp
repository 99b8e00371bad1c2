#include "scene/polygon_collector.h"

#include <cassert>
#include <cmath>
#include <utility>

#include "scene/message_text.h"
#include "scene/polygon_shape.h"

namespace cgw::scene_io {

namespace {
constexpr std::size_t kMinVertices = 3;

std::string format_point(const glm::dvec3& p) {
  // Appended piece by piece: `"(" + std::string` trips GCC 12's -Wrestrict false positive at -O3.
  std::string text = "(";
  text += format_number(p.x);
  text += ", ";
  text += format_number(p.y);
  text += ", ";
  text += format_number(p.z);
  text += ")";
  return text;
}

bool in_range(const glm::dvec3& p, double max_abs) {
  for (glm::length_t i = 0; i < 3; ++i) {
    if (!std::isfinite(p[i]) || std::abs(p[i]) > max_abs) return false;
  }
  return true;
}
}  // namespace

void PolygonCollector::check_vertex_count(std::size_t count, std::string_view location) const {
  if (count < kMinVertices) {
    reader_.fail(location, "a polygon needs at least 3 vertices, got " + std::to_string(count));
  }
  if (count > limits_.max_vertices_per_polygon) {
    reader_.fail(location, "a polygon may have at most max_vertices_per_polygon = " +
                               std::to_string(limits_.max_vertices_per_polygon) +
                               " vertices, got " + std::to_string(count));
  }
}

void PolygonCollector::add(Polygon polygon, bool has_color) {
  const std::string& where = polygon.origin;
  check_vertex_count(polygon.vertices.size(), where);
  assert(polygon.vertex_colors.empty() || polygon.vertex_colors.size() == polygon.vertices.size());
  assert(polygon.uvs.empty() || polygon.uvs.size() == polygon.vertices.size());
  assert(polygon.normals.empty() || polygon.normals.size() == polygon.vertices.size());

  // Readers check coordinates as they read them; transformed and OBJ vertices are checked here.
  for (std::size_t i = 0; i < polygon.vertices.size(); ++i) {
    if (!in_range(polygon.vertices[i], limits_.max_abs_coordinate)) {
      reader_.fail(where, "vertex " + std::to_string(i) + " " + format_point(polygon.vertices[i]) +
                              " is not finite or beyond max_abs_coordinate = " +
                              format_number(limits_.max_abs_coordinate));
    }
  }

  for (std::size_t i = 0; i < polygon.normals.size(); ++i) {
    const double length = glm::length(polygon.normals[i]);
    if (!(length > 0) || !std::isfinite(length)) {
      reader_.fail(where,
                   "normal " + std::to_string(i) + " " + format_point(polygon.normals[i]) +
                       " has no direction (zero or not finite); give a non-zero normal or none");
    }
  }

  const PolygonShape shape = measure_polygon(polygon.vertices);
  if (has_zero_area(shape)) {
    ++dropped_zero_area_;
    if (static_cast<std::size_t>(dropped_zero_area_) <= kMaxZeroAreaWarnings) {
      warnings_.push_back(where + ": zero area (collinear or repeated vertices); dropped");
    }
    return;
  }

  const double deviation = shape.max_plane_distance / shape.extent;
  if (deviation > limits_.planarity_tolerance) {
    reader_.fail(where, "polygon is not planar: a vertex lies " +
                            format_number(shape.max_plane_distance) + " from the best-fit plane, " +
                            format_number(deviation) + " of the polygon's extent " +
                            format_number(shape.extent) + "; planarity_tolerance is " +
                            format_number(limits_.planarity_tolerance));
  }

  if (kept_.size() >= limits_.max_polygons) {
    reader_.fail(where, "the scene has more than max_polygons = " +
                            std::to_string(limits_.max_polygons) + " polygons");
  }
  kept_.push_back(std::move(polygon));
  has_color_.push_back(has_color);
}

void PolygonCollector::finish(Scene& scene) {
  if (static_cast<std::size_t>(dropped_zero_area_) > kMaxZeroAreaWarnings) {
    warnings_.push_back(
        std::to_string(static_cast<std::size_t>(dropped_zero_area_) - kMaxZeroAreaWarnings) +
        " more zero-area polygons dropped");
  }
  for (std::size_t i = 0; i < kept_.size(); ++i) {
    kept_[i].id = static_cast<PolygonId>(i + 1);
    if (!has_color_[i]) kept_[i].color = default_polygon_color(kept_[i].id);
  }
  scene.polygons = std::move(kept_);
  scene.dropped_zero_area += dropped_zero_area_;
  kept_.clear();
  has_color_.clear();
}

}  // namespace cgw::scene_io
