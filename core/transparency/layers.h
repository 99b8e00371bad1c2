// A pixel's surfaces, front to back, found in one of the transparency family's orders
// (transparency_method.h). Layer L is an id frame like the visibility stage's, holding at each
// pixel its L-th surface from the front (background where it has fewer), so that every later stage
// (texturing, the surface buffer, shading) runs on a layer as it runs on the visible surface.
// A pixel's list ends at its first opaque surface from the front: nothing behind it shows.
#pragma once

#include <cstdint>
#include <functional>
#include <vector>

#include "pipeline/screen_scene.h"
#include "transparency/transparency_method.h"
#include "visibility/frame.h"

namespace cgw {

struct LayerCounts {
  std::uint64_t fragments = 0;         // (pixel, polygon) pairs looked at
  std::uint64_t fragments_sorted = 0;  // a-buffer: entries sorted in the pixels' lists
  std::uint64_t peeling_passes = 0;    // depth-peeling: z-buffer passes run
  std::uint64_t pixels_truncated = 0;  // pixels with more layers than max-layers (the rest lost)
  std::uint64_t fragments_cut = 0;     // discarded by alpha testing
  std::uint32_t max_layers_seen = 0;   // the most layers any pixel kept
};

struct Layers {
  std::vector<VisibilityFrame> frames;   // front to back; frames[0] the nearest
  std::vector<std::uint32_t> per_pixel;  // layers kept at each pixel
  LayerCounts counts;
};

// `opaque(id)` says whether a polygon ends a pixel's list; `keep(id, i, j)`, when given, whether
// polygon id's fragment at pixel (i, j) survives alpha testing (a discarded one is not there).
using FragmentTest = std::function<bool(PolygonId, int, int)>;
Layers collect_layers(const ScreenScene& screen, LayerOrder order, int max_layers,
                      const std::function<bool(PolygonId)>& opaque, const FragmentTest& keep = {});

}  // namespace cgw
