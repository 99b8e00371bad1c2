// Wavefront OBJ geometry for meshes: positions, normals, texture coordinates and faces, kept as
// written (faces stay polygons; no triangulation). Materials, lines and points are ignored.
#pragma once

#include <cstddef>
#include <glm/glm.hpp>
#include <string>
#include <string_view>
#include <vector>

namespace cgw::scene_io {

inline constexpr int kNoIndex = -1;

struct ObjCorner {
  int position = kNoIndex;  // 0-based, into ObjGeometry::positions; may be out of range
  int normal = kNoIndex;
  int uv = kNoIndex;
};

struct ObjGeometry {
  std::vector<glm::dvec3> positions;
  std::vector<glm::dvec3> normals;
  std::vector<glm::dvec2> uvs;
  std::vector<ObjCorner> corners;       // all faces' corners, face after face, in file order
  std::vector<std::size_t> face_sizes;  // corners per face
};

// Parses OBJ text with tinyobjloader. Throws SceneError(error_file, location, ...) carrying
// tinyobjloader's error text when it rejects the input, and naming `obj_name` and the line for a
// coordinate that is not a finite number or an index beyond int. Corner indices are not
// range-checked here: the mesh reader reports a bad index with the face it belongs to.
ObjGeometry parse_obj(const std::string& text, const std::string& error_file,
                      const std::string& location, const std::string& obj_name);

}  // namespace cgw::scene_io
