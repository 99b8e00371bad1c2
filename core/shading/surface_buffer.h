// The surface buffer: what every stage after visibility reads, the same for every visibility
// algorithm (it is computed from the id buffer alone). Per pixel centre:
//   1. the polygon seen there (id) and its material,
//   2. where in the polygon: the triangle of its triangulation (geometry/triangulate.h, the split
//      OpenGL is given too) and barycentric weights of its corners, so that ANY vertex attribute
//      (normal, colour, uv, a lit colour) interpolates the same way,
//   3. the weights perspective-correct (from the eye ray's exact hit on the polygon's plane) or,
//      to show the course's perspective distortion, affine in window space (`screen`),
//   4. from them: world position, interpolated normal, uv and its exact window derivatives (the
//      texture's footprint, which the texturing stage reads), the polygon's plane normal; normals
//      face the viewer (two-sided lighting, as GL_LIGHT_MODEL_TWO_SIDE: a polygon seen from
//      behind is lit on the side that is seen).
// The footprint: perspective-correct, the polygon's closed-form projective mapping at the pixel
// centre (texture/surface_mapping.h, what the texture family samples with, to the bit); screen-
// affine, uv interpolated linearly in window space across the triangle and its derivatives those
// of that affine map (the course's perspective distortion, which a texture shows best).
#pragma once

#include <array>
#include <cstdint>
#include <glm/glm.hpp>
#include <optional>
#include <string_view>
#include <vector>

#include "geometry/triangulate.h"
#include "pipeline/screen_scene.h"
#include "scene/scene.h"
#include "texture/footprint.h"
#include "visibility/frame.h"

namespace cgw {

enum class Interpolation { perspective, screen };
std::string_view to_string(Interpolation i);
std::optional<Interpolation> interpolation_from_string(std::string_view name);

// A polygon's triangles and plane in the form the buffer and the shading methods use.
struct PolygonGeometry {
  std::vector<Triangle> triangles;
  glm::dvec3 plane_normal{0.0};  // world space, unit, by the vertices' winding
  glm::dvec3 centroid{0.0};      // of the vertices (the flat method's lighting point)
  double facing = 1.0;           // +1 when the eye sees the side plane_normal points to, else -1
  glm::dvec3 facing_normal() const { return facing * plane_normal; }
};
PolygonGeometry polygon_geometry(const Polygon& polygon, const Camera& camera);

struct SurfaceBuffer {
  int width = 0, height = 0;
  Interpolation interpolation = Interpolation::perspective;
  std::vector<PolygonId> ids;           // as the visibility stage found them
  std::vector<std::uint32_t> triangle;  // index into geometry[id].triangles
  std::vector<glm::vec3> weights;       // barycentric weights of that triangle's corners
  std::vector<glm::dvec3> position;     // world space (double: scenes far from the origin)
  std::vector<glm::vec3> normal;  // interpolated vertex normals (not renormalised), facing the eye
  // Where the polygon has uvs (empty when no polygon seen has any): the footprint, field by field
  // (so that a row's run is a FootprintRun into them); u is NaN at a pixel without one (no uvs,
  // or the eye ray parallel to the plane).
  std::vector<double> u, v, du_dx, dv_dx, du_dy, dv_dy;
  std::vector<PolygonGeometry> geometry;  // by polygon id (empty for unseen polygons)
  std::uint64_t triangle_tests = 0;       // barycentric tests to find each pixel's triangle

  std::size_t pixel_count() const { return ids.size(); }
  const Triangle& corners(std::size_t pixel) const {
    return geometry[ids[pixel]].triangles[triangle[pixel]];
  }
  glm::dvec3 face_normal(std::size_t pixel) const { return geometry[ids[pixel]].facing_normal(); }
  bool has_footprint(std::size_t pixel) const { return !u.empty() && u[pixel] == u[pixel]; }
  // The footprints of pixels first .. first + n - 1 (all of which must have one).
  FootprintRun footprints(std::size_t first, std::size_t n) const {
    return {u.data() + first,
            v.data() + first,
            du_dx.data() + first,
            dv_dx.data() + first,
            du_dy.data() + first,
            dv_dy.data() + first,
            n};
  }
  // `values` per vertex of the pixel's polygon, weighted (a pixel with a polygon only).
  template <typename T>
  T interpolate(std::size_t pixel, const std::vector<T>& values) const {
    const Triangle& c = corners(pixel);
    const glm::vec3& w = weights[pixel];
    return T(double(w.x) * values[c[0]] + double(w.y) * values[c[1]] + double(w.z) * values[c[2]]);
  }
};

// The eye's position in world space (perspective), or the direction towards it (orthographic).
glm::dvec3 toward_eye(const Camera& camera, const glm::dvec3& p);

// `threads` bands of rows; `reuse` keeps its storage (a frame rendered again need not fault
// fresh pages in).
SurfaceBuffer build_surface_buffer(const Scene& scene, const ScreenScene& screen,
                                   const VisibilityFrame& visible, Interpolation interpolation,
                                   int threads = 1, SurfaceBuffer reuse = {});

}  // namespace cgw
