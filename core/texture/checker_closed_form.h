// The closed-form truth of a procedural checkerboard: the exact average of the checker over a
// pixel square seen through the exact perspective mapping (the pixel's box, as the supersampled
// truth takes it, with no sampling error):
//   1. window (x, y) maps to texel coordinates projectively (ProjectiveUv), so every square's
//      edge s = k or t = k is a straight line in the window,
//   2. the pixel square clipped to the front of the plane and then to one square's four edge
//      half-planes is a convex polygon, whose window area the shoelace formula gives exactly,
//   3. the pixel's colour is color_b + (color_a - color_b) * (area on color_a squares) / area.
// The checker's squares are its texels as little squares (nearest reconstruction), edges on
// texel boundaries: the pattern itself. It exists where the texture is a procedural checker
// repeated on both axes and the pixel's footprint is bounded: a pixel reaching over the horizon,
// or covering more than kMaxClosedFormSquares squares, has none (nullopt).
#pragma once

#include <cstddef>
#include <glm/glm.hpp>
#include <optional>

#include "scene/texture_desc.h"
#include "texture/surface_mapping.h"
#include "texture/textured_render.h"

namespace cgw {

inline constexpr std::size_t kMaxClosedFormSquares = 1 << 18;
// The squares one frame's closed form may clip in all (the shipped checker scenes need at most
// 1.5e7): past it the remaining pixels take the supersampled truth, and the truth says so
// (truth/closed_form_over_budget_pixels), so a uv of 2^31 costs seconds, not a quarter hour.
inline constexpr std::size_t kClosedFormSquareBudget = std::size_t{1} << 25;

// True when `desc` is a texture the closed form covers.
bool has_checker_closed_form(const TextureDesc& desc);

struct CheckerAverage {
  glm::vec3 color{0.0f};    // linear
  std::size_t squares = 0;  // squares clipped (the work done)
};
// The checker of `desc` averaged over window pixel (i, j) of mapping `map`.
// nullopt too when the pixel would clip more than `max_squares` (then *needed, if given, is
// how many it would).
std::optional<CheckerAverage> checker_pixel_average(const TextureDesc& desc,
                                                    const ProjectiveUv& map, int i, int j,
                                                    std::size_t max_squares = kMaxClosedFormSquares,
                                                    double* needed = nullptr);

// The closed form at every seen pixel of a checker-textured polygon where it exists (`textured`
// marks those pixels; the polygon's combine function applied, as in the supersampled truth).
// texture/samples counts them, texture/closed_form_squares the squares clipped,
// texture/closed_form_over_budget_pixels those left out when kClosedFormSquareBudget ran out.
TexturedFrame checker_closed_form_truth(const Scene& scene, const ScreenScene& screen,
                                        const VisibilityFrame& visible,
                                        std::size_t square_budget = kClosedFormSquareBudget);

}  // namespace cgw
