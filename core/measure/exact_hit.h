// The polygon a pixel centre's eye ray really meets first, decided in exact arithmetic: on the
// polygons' eye-space vertices as the pipeline computed them (doubles, taken as exact numbers)
// and the eye ray through the pixel centre (also doubles) — no snapping to the 1/256-pixel
// grid, no rounding in the intersection. Used to judge the pixels where two ray casters that
// round differently (ours: snapped coverage, double depth; Embree: floats) name different
// polygons.
//
// Exact up to a bound: determinants and depth products are formed in binary128 (113-bit
// significand), where products of two doubles are exact, with a bound on what the remaining
// roundings can do. A sign or an order inside that bound (an edge through the ray, two depths
// equal to 1e-30) is reported as too close to call, never guessed; so is a polygon of more than
// three vertices (the test is the triangle's).
#pragma once

#include <cstddef>
#include <span>
#include <vector>

#include "pipeline/screen_scene.h"

namespace cgw {

// Two answers at one pixel (polygon ids; kBackgroundId for none), to be judged.
struct PixelAnswers {
  int i = 0, j = 0;
  PolygonId first = kBackgroundId, second = kBackgroundId;
};

enum class ExactVerdict { first_right, second_right, neither_right, too_close };
// Where the two answers part: on whether the ray meets a polygon at all (coverage: the
// snapped and the exact polygon disagree, near an edge), or only on which of two polygons that
// both cover the pixel, snapped and exactly, is nearer (depth).
enum class Disagreement { coverage, depth };

struct Judgement {
  ExactVerdict verdict = ExactVerdict::too_close;
  Disagreement kind = Disagreement::coverage;
  PolygonId exact = kBackgroundId;  // the exact answer, when the verdict is not too_close
  // From the pixel centre to the nearest edge of the two answers' polygons and the exact one,
  // in pixels, with their unsnapped window vertices (infinity when all are background).
  double edge_distance = 0.0;
};

// For each pixel: the nearest polygon its centre's eye ray meets within [near, far], among all
// whose pixel bounds (one pixel wider) hold it, against the two answers. One pass over the
// polygons for all pixels.
std::vector<Judgement> judge_pixels(const ScreenScene& scene, std::span<const PixelAnswers> pixels);

const char* to_string(ExactVerdict verdict);

}  // namespace cgw
