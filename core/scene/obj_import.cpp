#include "scene/obj_import.h"

#include <tiny_obj_loader.h>

#include <charconv>
#include <cmath>
#include <cstdint>
#include <limits>
#include <numeric>
#include <sstream>
#include <string_view>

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

bool is_blank(char c) { return c == ' ' || c == '\t' || c == '\r'; }

std::vector<std::string_view> words_of(std::string_view line) {
  std::vector<std::string_view> words;
  std::size_t k = 0;
  while (k < line.size()) {
    while (k < line.size() && is_blank(line[k])) ++k;
    const std::size_t start = k;
    while (k < line.size() && !is_blank(line[k])) ++k;
    if (k > start) words.push_back(line.substr(start, k - start));
  }
  return words;
}

bool finite_number(std::string_view word) {
  if (!word.empty() && word.front() == '+') word.remove_prefix(1);
  double value = 0.0;
  const char* end = word.data() + word.size();
  const auto [stop, ec] = std::from_chars(word.data(), end, value);
  return !word.empty() && ec == std::errc{} && stop == end && std::isfinite(value);
}

// An OBJ index: nonzero, negative ones counting back from the last element, within int.
bool valid_index(std::string_view part) {
  std::int64_t value = 0;
  const char* end = part.data() + part.size();
  const auto [stop, ec] = std::from_chars(part.data(), end, value);
  return ec == std::errc{} && stop == end && value != 0 &&
         value >= -std::numeric_limits<int>::max() && value <= std::numeric_limits<int>::max();
}

// tinyobjloader reads "nan" or "inf" as 0 and lets an index overflow: the numbers of the lines
// that carry geometry are checked here first, so each bad one is refused with its line.
void check_obj_numbers(std::string_view text, const std::string& error_file,
                       const std::string& location, const std::string& obj_name) {
  std::size_t line_number = 0;
  for (std::size_t start = 0; start < text.size();) {
    std::size_t end = text.find('\n', start);
    if (end == std::string_view::npos) end = text.size();
    const std::string_view line = text.substr(start, end - start);
    start = end + 1;
    ++line_number;
    const std::vector<std::string_view> words = words_of(line);
    if (words.empty()) continue;
    const auto fail = [&](const std::string& message) {
      throw SceneError(error_file, location,
                       obj_name + " line " + std::to_string(line_number) + ": " + message);
    };
    const std::string_view key = words[0];
    if (key == "v" || key == "vn" || key == "vt") {
      for (std::size_t k = 1; k < words.size(); ++k) {
        if (!finite_number(words[k])) {
          fail("'" + shorten(std::string(words[k]), 40) + "' is not a finite number (\"" +
               std::string(key) + "\" takes numbers such as 1.5 or -2e3)");
        }
      }
    } else if (key == "f") {
      for (std::size_t k = 1; k < words.size(); ++k) {
        std::string_view corner = words[k];
        for (std::size_t part = 0; !corner.empty() || part == 0; ++part) {
          const std::size_t slash = corner.find('/');
          const std::string_view index = corner.substr(0, slash);
          // "v//vn" leaves the texture coordinate empty; the position never is.
          if ((!index.empty() || part == 0) && !valid_index(index)) {
            fail("face corner '" + shorten(std::string(words[k]), 40) +
                 "' has an index that is not a nonzero whole number within +-" +
                 std::to_string(std::numeric_limits<int>::max()));
          }
          if (slash == std::string_view::npos) break;
          corner.remove_prefix(slash + 1);
        }
      }
    }
  }
}

glm::dvec3 vec3_at(const std::vector<tinyobj::real_t>& values, std::size_t i) {
  return {values[3 * i], values[3 * i + 1], values[3 * i + 2]};
}
}  // namespace

ObjGeometry parse_obj(const std::string& text, const std::string& error_file,
                      const std::string& location, const std::string& obj_name) {
  check_obj_numbers(text, error_file, location, obj_name);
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
