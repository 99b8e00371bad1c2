#include "pipeline/depth_complexity.h"

namespace cgw {

std::vector<std::uint32_t> count_depth_complexity(const ScreenScene& scene) {
  const int width = scene.width();
  std::vector<std::uint32_t> counts(
      static_cast<std::size_t>(width) * static_cast<std::size_t>(scene.height()), 0);
  std::vector<PixelSpan> spans;
  std::vector<std::int64_t> scratch;
  for (const ScreenPolygon& p : scene.polygons) {
    for (int j = p.row_begin; j < p.row_end; ++j) {
      spans.clear();
      covered_spans(p.edges, j, width, spans, scratch);
      const std::size_t row = static_cast<std::size_t>(j) * static_cast<std::size_t>(width);
      for (const PixelSpan& s : spans) {
        for (int i = s.begin; i < s.end; ++i) ++counts[row + static_cast<std::size_t>(i)];
      }
    }
  }
  return counts;
}

std::uint32_t polygons_containing_sample(const ScreenScene& scene, int i, int j) {
  std::uint32_t n = 0;
  for (const ScreenPolygon& p : scene.polygons) {
    const bool in_bounds = i >= p.col_begin && i < p.col_end && j >= p.row_begin && j < p.row_end;
    if (in_bounds && covers_sample(p.edges, i, j)) ++n;
  }
  return n;
}

}  // namespace cgw
