// Showing a radiosity solution from the scene's camera, view independent as it is:
//   1. the elements as polygons (id = element + 1) with the display radiosity as their colour
//      and the vertex radiosities as vertex colours, scaled by the exposure,
//   2. drawn by any registered visibility algorithm (visibility/run.h),
//   3. flat: each pixel the colour of its element; gouraud: the vertex colours interpolated
//      (perspective-correct, through the surface buffer's triangle and weights, the same
//      interpolation as every other vertex attribute: shading/surface_buffer.h).
#pragma once

#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "io/image.h"
#include "radiosity/form_factor/hemicube.h"
#include "radiosity/radiosity.h"

namespace cgw {

enum class RadiosityDisplay { flat, gouraud };
std::string_view to_string(RadiosityDisplay display);
std::optional<RadiosityDisplay> radiosity_display_from_string(std::string_view name);

struct DisplayOptions {
  std::string visibility = "zbuffer";
  double exposure = 0.0;  // radiosity times exposure is the linear colour; 0: auto_exposure()
};

struct RadiosityImage {
  int width = 0, height = 0;
  double exposure = 1.0;
  std::vector<glm::vec3> color;  // linear RGB, exposed, not clamped
  Image8 image() const;          // clamped, sRGB-encoded
};

// 1 / the brightest element that emits nothing (the lights saturate), else 1 / the brightest.
double auto_exposure(const RadiosityRun& run);

RadiosityImage render_radiosity(const Scene& scene, const RadiosityRun& run,
                                RadiosityDisplay display, const DisplayOptions& options = {});

// A row of the patches' form factors as a heat map over the scene: every element coloured by
// F_pq of its patch q (black for 0, the heat ramp up to white for the row's largest), patch p
// itself in magenta; `exposure` is 1 / that largest F. A patch out of range is a UsageError.
RadiosityImage render_form_factor_row(const Scene& scene, const RadiosityRun& run,
                                      std::size_t patch, const DisplayOptions& options = {});

// What an element's hemicube sees, unfolded (unfold_hemicube): each pixel the display radiosity
// of the patch it sees, times the exposure (0: auto_exposure()); nothing seen black, the
// canvas's corners grey.
RadiosityImage render_hemicube(const RadiosityRun& run, const HemicubeFaces& faces,
                               double exposure = 0.0);

}  // namespace cgw
