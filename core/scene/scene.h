// The world as a scene file describes it: image, camera, and planar polygons in world space.
// Meshes are expanded into polygons at load time, so every algorithm sees one flat list.
#pragma once

#include <cstdint>
#include <filesystem>
#include <glm/glm.hpp>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "scene/texture_desc.h"

namespace cgw {

using PolygonId = std::uint32_t;
inline constexpr PolygonId kBackgroundId = 0;  // ids of polygons start at 1

enum class Projection { perspective, orthographic };

// The user-facing names ("perspective", "orthographic"), shared by the scene file, CLI and GUI.
std::string_view to_string(Projection projection);
std::optional<Projection> projection_from_string(std::string_view name);

struct ImageSpec {
  int width = 320;
  int height = 240;
  glm::vec3 background{0.08f, 0.08f, 0.1f};  // linear RGB in [0,1]
};

struct Camera {
  Projection projection = Projection::perspective;
  glm::dvec3 eye{0.0, 0.0, 5.0};
  glm::dvec3 target{0.0, 0.0, 0.0};
  glm::dvec3 up{0.0, 1.0, 0.0};
  double fovy_deg = 45.0;     // perspective: vertical field of view
  double ortho_height = 4.0;  // orthographic: world-space height of the view volume
  double near = 0.1;          // distances along the view direction, 0 < near < far
  double far = 100.0;
};

struct Polygon {
  PolygonId id = kBackgroundId;      // 1 + index in file order after meshes are expanded
  std::vector<glm::dvec3> vertices;  // planar, 3 or more, convex or concave
  glm::vec3 color{1.0f};             // linear RGB in [0,1]
  // Optional per-vertex attributes: each is empty or has one entry per vertex.
  std::vector<glm::vec3> vertex_colors;
  std::vector<glm::dvec2> uvs;
  std::vector<glm::dvec3> normals;
  std::string origin;  // where it came from, e.g. "polygons[3]", "meshes[0].triangles[5]"
  std::string name;    // the polygon's or its mesh's "name" from the file; may be empty
  // The scene object it belongs to, for culling whole objects: 0 = a lone polygon (its own
  // object), m + 1 = a face of meshes[m].
  std::uint32_t object = 0;
  // Texturing: index into Scene::textures or -1; the filter's registry name (empty: the
  // caller's choice) and how the texel combines with `color`. A mesh gives all its faces the
  // same; `texture_origin` is the object that wrote the keys ("polygons[3]", "meshes[0]"), which
  // errors about the texture or the filter name.
  std::string texture_name;  // as written; resolved into `texture` after all sections are read
  std::string texture_origin;
  int texture = -1;
  std::string texture_filter;
  TextureCombine texture_combine = TextureCombine::replace;
};

// The colour of a polygon whose file gives none: a fixed palette indexed by id (golden-ratio hue
// steps), so neighbouring ids differ clearly and every run colours a scene the same way.
// Channels lie in [0.25, 0.95].
glm::vec3 default_polygon_color(PolygonId id);

// From-region visibility (docs/acceleration.md): a scene may be divided into cells (rooms, as
// boxes whose interiors do not overlap) joined by portals (doorways: flat rectangles in the
// wall two cells share). y is up; walls are vertical, so a portal is flat in x or in z.
struct Cell {
  std::string name;
  glm::dvec3 lo{0.0}, hi{0.0};
  // Its potentially visible set, computed ahead of time by precompute_region_pvs()
  // (accel/region_pvs.h): the cells, and the polygons, that may be seen from anywhere in it.
  std::vector<std::size_t> pvs_cells;
  std::vector<PolygonId> pvs_polygons;
};
struct Portal {
  std::size_t from = 0, to = 0;  // indices into Scene::cells
  glm::dvec3 lo{0.0}, hi{0.0};   // the opening, flat along one horizontal axis
  std::string origin;            // "portals[2]", for messages
};

struct Scene {
  std::string source;       // file name (or a label for in-memory scenes)
  std::string description;  // free text from the file's "description", shown to users
  ImageSpec image;
  Camera camera;
  std::vector<Polygon> polygons;      // polygons[i].id == i + 1
  std::vector<Cell> cells;            // empty unless the file divides the scene into cells
  std::vector<Portal> portals;
  std::vector<TextureDesc> textures;  // in file order; polygons refer to them by index
  std::vector<std::string> warnings;  // non-fatal findings, e.g. dropped zero-area polygons
  int dropped_zero_area = 0;
};

}  // namespace cgw
