#include "scene/obj_import.h"

#include <tiny_obj_loader.h>

#include <numeric>
#include <sstream>

#include "scene/message_text.h"
#include "scene/scene_loader.h"

namespace cgw::scene_io {

namespace {
constexpr std::size_t kMaxObjMessageBytes = 240;
constexpr bool kTriangulate = false;          // faces stay the polygons the file wrote
constexpr bool kDefaultVertexColors = false;  // no invented white vertex colours

// tinyobjloader's messages end in newlines and may hold several lines.
std::string one_line(std::string text) {
  while (!text.empty() && (text.back() == '\n' || text.back() == '\r')) text.pop_back();
  for (char& c : text) {
    if (c == '\n' || c == '\r') c = ' ';
  }
  return shorten(text, kMaxObjMessageBytes);
}

glm::dvec3 vec3_at(const std::vector<tinyobj::real_t>& values, std::size_t i) {
  return {values[3 * i], values[3 * i + 1], values[3 * i + 2]};
}
}  // namespace

ObjGeometry parse_obj(const std::string& text, const std::string& error_file,
                      const std::string& location) {
  tinyobj::attrib_t attrib;
  std::vector<tinyobj::shape_t> shapes;
  std::vector<tinyobj::material_t> materials;
  std::string warning, error;
  std::istringstream stream(text);
  // No material reader: "mtllib" lines are skipped, so an OBJ never opens other files.
  const bool ok = tinyobj::LoadObj(&attrib, &shapes, &materials, &warning, &error, &stream, nullptr,
                                   kTriangulate, kDefaultVertexColors);
  if (!ok) {
    throw SceneError(error_file, location,
                     "OBJ file rejected: " + (error.empty() ? "unknown error" : one_line(error)));
  }

  ObjGeometry geometry;
  geometry.positions.reserve(attrib.vertices.size() / 3);
  for (std::size_t i = 0; i < attrib.vertices.size() / 3; ++i) {
    geometry.positions.push_back(vec3_at(attrib.vertices, i));
  }
  for (std::size_t i = 0; i < attrib.normals.size() / 3; ++i) {
    geometry.normals.push_back(vec3_at(attrib.normals, i));
  }
  for (std::size_t i = 0; i < attrib.texcoords.size() / 2; ++i) {
    geometry.uvs.push_back({attrib.texcoords[2 * i], attrib.texcoords[2 * i + 1]});
  }

  // Shapes ("o"/"g" sections) follow the file, so concatenating them keeps the faces' file order.
  for (const tinyobj::shape_t& shape : shapes) {
    const tinyobj::mesh_t& mesh = shape.mesh;
    // tinyobjloader stores face sizes as unsigned char: a face of 256+ corners wraps around, and
    // the sizes no longer add up to the corners it stored.
    const std::size_t counted = std::accumulate(mesh.num_face_vertices.begin(),
                                                mesh.num_face_vertices.end(), std::size_t{0});
    if (counted != mesh.indices.size()) {
      throw SceneError(error_file, location,
                       "OBJ file has a face with more than 255 vertices, which the OBJ importer "
                       "(tinyobjloader) cannot represent");
    }
    for (const tinyobj::index_t& index : mesh.indices) {
      geometry.corners.push_back({index.vertex_index, index.normal_index, index.texcoord_index});
    }
    for (const unsigned char size : mesh.num_face_vertices) geometry.face_sizes.push_back(size);
  }
  return geometry;
}

}  // namespace cgw::scene_io
