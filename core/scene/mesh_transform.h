// A mesh's "transform": either scale -> rotate (X, then Y, then Z, degrees) -> translate, or one
// row-major 4x4 affine matrix. Points take the matrix; normals take its inverse transpose, which
// keeps them perpendicular to surfaces under non-uniform scaling.
#pragma once

#include <glm/glm.hpp>
#include <string_view>

#include "scene/json_reader.h"

namespace cgw::scene_io {

struct MeshTransform {
  glm::dmat4 point_matrix{1.0};
  glm::dmat3 normal_matrix{1.0};

  glm::dvec3 apply_to_point(const glm::dvec3& p) const;
  glm::dvec3 apply_to_normal(const glm::dvec3& n) const;  // unit length unless n is zero
};

// Reads a "transform" object. Rejects a matrix given with scale/rotate/translate, a matrix whose
// last row is not [0, 0, 0, 1], and singular transforms (which would flatten the mesh).
MeshTransform read_mesh_transform(const JsonReader& reader, const Json& value,
                                  std::string_view path);

}  // namespace cgw::scene_io
