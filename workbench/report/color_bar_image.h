// A heat map's colour bar (measure/visualize.h's ColorBar) drawn into an image, for the PNGs the
// CLI writes and the contact sheets: the title (what the values are, their unit and scale), the
// colours from low to high, and the labelled values under them.
#pragma once

#include "io/image.h"
#include "measure/visualize.h"
#include "report/text_renderer.h"

namespace cgw {

// The height a bar takes, title and labels included.
int color_bar_height(const TextRenderer& text);
// Draws `bar` with its top-left corner at (x, y), `width` wide; labels that would overlap the one
// before them are left out.
void draw_color_bar(Image8& image, int x, int y, int width, const ColorBar& bar,
                    const TextRenderer& text);
// `map` with its bar under it, on the contact sheets' background; at least kMinColorBarWidth wide.
inline constexpr int kMinColorBarWidth = 240;
Image8 with_color_bar(const Image8& map, const ColorBar& bar);

}  // namespace cgw
