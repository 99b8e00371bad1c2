#include "shading/flat_color.h"

namespace cgw {

Image8 shade_flat(const VisibilityFrame& frame, const Scene& scene) {
  // Colours are converted once per polygon, not once per pixel.
  std::vector<Rgb8> palette(scene.polygons.size() + 1);
  palette[kBackgroundId] = linear_to_srgb8(scene.image.background);
  for (const Polygon& p : scene.polygons) palette[p.id] = linear_to_srgb8(p.color);
  Image8 image(frame.width, frame.height);
  for (std::size_t k = 0; k < frame.ids.size(); ++k) {
    const PolygonId id = frame.ids[k];
    image.pixels[k] = id < palette.size() ? palette[id] : Rgb8{255, 0, 255};
  }
  return image;
}

}  // namespace cgw
