// Depth order for Warnock, the same at every sample as the reference's (raycast.cpp):
//  - at one sample: the window depth planes (DepthPlane::at_pixel_centre, double) decide when
//    they differ by more than their rounding could explain; when they might tie, the
//    reference's own expression (the eye ray meeting the eye-space plane) decides, ties to the
//    lower id. Two polygons whose planes cross exactly at a pixel centre (easy to build with
//    round numbers) then go the reference's way, which the rounded planes alone cannot promise;
//  - over a window: "in front at every sample" is proved from the corner samples, with twice
//    the tie margin, so that no sample of the window is a possible tie.
#pragma once

#include <cstdint>

#include "pipeline/screen_scene.h"
#include "visibility/warnock_classify.h"

namespace cgw::warnock {

// Does polygon a (depth za = a.depth.at_pixel_centre(i, j)) beat polygon b (depth zb) at the
// sample of pixel (i, j)? `reference_decisions` counts the possible ties handed to the
// reference's expression.
bool wins_at_sample(const ScreenScene& scene, const ScreenPolygon& a, double za,
                    const ScreenPolygon& b, double zb, int i, int j,
                    std::uint64_t& reference_decisions);

// Does `front` beat `back` by wins_at_sample() at EVERY sample of the window, without a
// possible tie at any of them? The depth planes are affine, so the gap between them is extreme
// at the window's corner samples; so is the rounding bound, which keeps the answer exact at the
// interior samples too. Planes that are the same eye-space plane tie at every sample, and then
// the lower id wins everywhere. `comparisons` counts the corner comparisons made.
bool in_front_everywhere(const ScreenPolygon& front, const ScreenPolygon& back,
                         const Window& window, std::uint64_t& comparisons);

}  // namespace cgw::warnock
