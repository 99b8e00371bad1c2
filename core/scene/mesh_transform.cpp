#include "scene/mesh_transform.h"

#include <array>
#include <cmath>
#include <glm/gtc/matrix_transform.hpp>

#include "scene/message_text.h"

namespace cgw::scene_io {

namespace {
constexpr std::string_view kScale = "scale";
constexpr std::string_view kRotate = "rotate";
constexpr std::string_view kTranslate = "translate";
constexpr std::string_view kMatrix = "matrix";
constexpr std::array<std::string_view, 4> kTransformKeys = {kScale, kRotate, kTranslate, kMatrix};
constexpr std::size_t kMatrixSide = 4;
constexpr std::size_t kMatrixEntries = kMatrixSide * kMatrixSide;

glm::dvec3 read_scale(const JsonReader& reader, const Json& value, std::string_view path) {
  if (value.is_number()) return glm::dvec3(reader.number(value, path));
  if (value.is_array()) return reader.numbers3(value, path);
  reader.fail(path,
              "expected a number or an array of 3 numbers [sx, sy, sz], got " + describe(value));
}

glm::dmat4 components_matrix(const JsonReader& reader, const Json& value, std::string_view path) {
  glm::dvec3 scale{1.0}, rotate_deg{0.0}, translate{0.0};
  if (const Json* s = find_member(value, kScale))
    scale = read_scale(reader, *s, key_path(path, kScale));
  if (const Json* r = find_member(value, kRotate)) {
    rotate_deg = reader.numbers3(*r, key_path(path, kRotate));
  }
  if (const Json* t = find_member(value, kTranslate)) {
    translate = reader.point(*t, key_path(path, kTranslate));
  }
  // Applied right to left: scale first, then X, Y and Z rotations, then the translation.
  const glm::dmat4 identity{1.0};
  return glm::translate(identity, translate) *
         glm::rotate(identity, glm::radians(rotate_deg.z), glm::dvec3{0.0, 0.0, 1.0}) *
         glm::rotate(identity, glm::radians(rotate_deg.y), glm::dvec3{0.0, 1.0, 0.0}) *
         glm::rotate(identity, glm::radians(rotate_deg.x), glm::dvec3{1.0, 0.0, 0.0}) *
         glm::scale(identity, scale);
}

glm::dmat4 row_major_matrix(const JsonReader& reader, const Json& value, std::string_view path) {
  if (!value.is_array() || value.size() != kMatrixEntries) {
    reader.fail(
        path, "expected an array of 16 numbers (a 4x4 matrix, row by row), got " + describe(value));
  }
  glm::dmat4 m{1.0};
  for (std::size_t row = 0; row < kMatrixSide; ++row) {
    for (std::size_t col = 0; col < kMatrixSide; ++col) {
      const std::size_t i = row * kMatrixSide + col;
      // glm indexes matrices column first.
      m[static_cast<glm::length_t>(col)][static_cast<glm::length_t>(row)] =
          reader.number(value[i], index_path(path, i));
    }
  }
  if (m[0][3] != 0.0 || m[1][3] != 0.0 || m[2][3] != 0.0 || m[3][3] != 1.0) {
    reader.fail(path, "the last row must be [0, 0, 0, 1]: only affine transforms are allowed");
  }
  return m;
}
}  // namespace

glm::dvec3 MeshTransform::apply_to_point(const glm::dvec3& p) const {
  return glm::dvec3(point_matrix * glm::dvec4(p, 1.0));
}

glm::dvec3 MeshTransform::apply_to_normal(const glm::dvec3& n) const {
  const glm::dvec3 m = normal_matrix * n;
  const double length = glm::length(m);
  return length > 0.0 ? m / length : m;
}

MeshTransform read_mesh_transform(const JsonReader& reader, const Json& value,
                                  std::string_view path) {
  reader.expect_object(value, path, kTransformKeys);
  MeshTransform transform;
  if (const Json* matrix = find_member(value, kMatrix)) {
    if (value.size() > 1) {
      reader.fail(path, "give either \"matrix\" or \"scale\"/\"rotate\"/\"translate\", not both");
    }
    transform.point_matrix = row_major_matrix(reader, *matrix, key_path(path, kMatrix));
  } else {
    transform.point_matrix = components_matrix(reader, value, path);
  }
  const glm::dmat3 linear{transform.point_matrix};
  const double determinant = glm::determinant(linear);
  if (!std::isfinite(determinant) || determinant == 0.0) {
    reader.fail(path, "the transform is singular (determinant " + format_number(determinant) +
                          "); it would flatten the mesh");
  }
  transform.normal_matrix = glm::transpose(glm::inverse(linear));
  return transform;
}

}  // namespace cgw::scene_io
