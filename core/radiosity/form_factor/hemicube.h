// The hemicube's delta form factors (Cohen and Greenberg 1985, "The hemi-cube: a radiosity
// solution for complex environments"): a half cube of side 2 around a differential area at its
// centre, the top face at height 1 over the area, each face cut into pixels of area dA. A pixel
// at (x, y) on the top face, or at (y, z) on a side face (z the height over the area), is worth
//   top:   dF = dA / (pi (x^2 + y^2 + 1)^2)
//   side:  dF = z dA / (pi (y^2 + z^2 + 1)^2)
// of the energy leaving the area: the pixel's solid angle times cos(theta) / pi. Their sum over
// the five faces tends to 1 as the resolution grows.
#pragma once

#include <array>
#include <cstddef>
#include <glm/glm.hpp>
#include <limits>
#include <vector>

#include "common/options.h"
#include "radiosity/mesh.h"

namespace cgw {

double hemicube_top_delta(double x, double y, double pixel_area);
double hemicube_side_delta(double y, double z, double pixel_area);

// The delta form factors of one face at `resolution` x `resolution` pixels, row-major, row 0 at
// the top of the image. Top face: every pixel. Side face: rows above the area's plane (the upper
// half of the image, which is what a camera looking sideways with the normal as its up vector
// sees there), 0 below it.
struct HemicubeWeights {
  int resolution = 0;
  std::vector<double> top, side;
  double sum() const;  // the top face and four side faces together
};
HemicubeWeights hemicube_weights(int resolution);

// The five faces an element's hemicube draws (form_factor/hemicube.cpp), for pictures: each pixel
// the patch (index + 1) whose front it sees, 0 for nothing or a patch's back.
struct HemicubeFace {
  glm::dvec3 forward{0.0}, up{0.0};  // the face's camera
  std::vector<PolygonId> ids;        // resolution^2, row 0 at the top
};
struct HemicubeFaces {
  int resolution = 0;
  glm::dvec3 normal{0.0}, u{0.0}, v{0.0};  // the element's frame: the top face's up is u
  std::array<HemicubeFace, 5> faces;       // top, then the sides along +u, -u, +v, -v
};
// With the hemicube method's options ("resolution", "visibility", "depth-format"; defaults
// filled in). An element out of range or a bad option is a UsageError.
HemicubeFaces draw_hemicube(const RadiosityMesh& mesh, std::size_t element,
                            const OptionValues& options);

// The hemicube unfolded into a cross on a 2R x 2R canvas: the top face in the middle, each side's
// upper half folded out from the top face's edge it shares. Per canvas pixel, the index into the
// faces (face * R^2 + row * R + column) that it shows, or kNotOnTheHemicube in the corners.
inline constexpr std::size_t kNotOnTheHemicube = std::numeric_limits<std::size_t>::max();
std::vector<std::size_t> unfold_hemicube(const HemicubeFaces& faces);

}  // namespace cgw
