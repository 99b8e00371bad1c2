// The z-buffer's bins (visibility/zbuffer_bins.h): every polygon lands in exactly the bands its
// rows reach, in scene order, chunk after chunk within the stated bound; and a z-buffer drawn
// over several chunks and bands still covers each pixel exactly as the exact ray caster does.
#include "visibility/zbuffer_bins.h"

#include <gtest/gtest.h>

#include <map>

#include "measure/triangle_soup.h"
#include "measure/visibility_experiment.h"

namespace cgw {
namespace {

TEST(ZBufferBins, EachPolygonLandsInTheBandsItsRowsReachInOrderChunkByChunk) {
  const ScreenScene scene =
      build_screen_scene(make_triangle_soup({.triangles = BandBins::kChunkEntries + 30000,
                                             .width = 96,
                                             .height = 72,
                                             .depth_complexity = 40,
                                             .seed = 3}));
  constexpr int kBandRows = 10;  // 72 rows: 7 full bands and a last one of 2 rows
  for (int parts : {1, 3}) {     // one thread binning, or three binning consecutive shares
    BandBins bins(scene.height(), kBandRows, parts);
    ASSERT_EQ(bins.bands(), 8);
    EXPECT_EQ(bins.row_end(7), 72);
    std::map<PolygonId, int> seen_per_polygon;  // polygon -> bands it was found in
    std::size_t chunks = 0;
    for (std::size_t next = 0; next < scene.polygons.size();) {
      const std::size_t first = next;
      next = bins.fill(scene, next);
      ASSERT_GT(next, first) << "a chunk takes at least one polygon";
      ++chunks;
      std::size_t entries = 0;
      for (int b = 0; b < bins.bands(); ++b) {
        PolygonId previous = kBackgroundId;
        for (int part = 0; part < bins.parts(); ++part) {
          for (const BandPolygon& p : bins.band(part, b)) {
            ++entries;
            EXPECT_GT(p.id, previous) << "band " << b << " keeps scene (id) order across parts";
            previous = p.id;
            EXPECT_LT(p.row_begin, bins.row_end(b));
            EXPECT_GT(p.row_end, bins.row_begin(b));
            ++seen_per_polygon[p.id];
          }
        }
      }
      // Within the bound, give or take the bands of the polygon that crossed it in each part.
      EXPECT_LE(entries, BandBins::kChunkEntries + static_cast<std::size_t>(parts * bins.bands()));
    }
    EXPECT_GE(chunks, 2u) << parts;
    std::size_t with_rows = 0;
    for (const ScreenPolygon& p : scene.polygons) {
      if (p.row_end <= p.row_begin) {
        EXPECT_EQ(seen_per_polygon.count(p.id), 0u);
        continue;
      }
      ++with_rows;
      const int expected = (p.row_end - 1) / kBandRows - p.row_begin / kBandRows + 1;
      EXPECT_EQ(seen_per_polygon[p.id], expected) << "polygon " << p.id << ", parts " << parts;
    }
    EXPECT_EQ(seen_per_polygon.size(), with_rows);
  }
}

TEST(ZBufferBins, ManyChunksAndBandsCoverPixelsAsTheScanlineZBufferAndFindTheExactIds) {
  // More polygons than one chunk holds, at an image tall enough for several bands: coverage
  // (depth complexity) must equal the scanline z-buffer's (its own edge tables, one sweep)
  // pixel for pixel, the ids may differ from the exact ray caster's only where two depths
  // round to one float, and the thread count changes nothing.
  const ScreenScene scene =
      build_screen_scene(make_triangle_soup({.triangles = BandBins::kChunkEntries + 20000,
                                             .width = 256,
                                             .height = 600,
                                             .depth_complexity = 12,
                                             .seed = 9}));
  const VisibilityExperiment e = run_visibility_experiment(
      scene, parse_visibility_choices("scanline-zbuffer,zbuffer,zbuffer:threads=2"), {}, 1);
  ASSERT_EQ(e.results.size(), 3u);
  EXPECT_EQ(e.reference_name.rfind(kReferenceStandIn, 0), 0u) << e.reference_name;
  const VisibilityFrame& scanline = e.results[0].run.frame;
  const VisibilityFrame& one = e.results[1].run.frame;
  const VisibilityFrame& two = e.results[2].run.frame;
  EXPECT_EQ(one.depth_complexity, scanline.depth_complexity);
  EXPECT_LT(e.results[1].error.fraction, 1e-3) << e.results[1].error.pixels_differing;
  EXPECT_EQ(two.ids, one.ids);
  EXPECT_EQ(two.depth, one.depth);
  EXPECT_EQ(two.counters.get("visibility/depth_writes"),
            one.counters.get("visibility/depth_writes"));
  std::uint64_t fragments = 0;
  for (std::uint32_t c : one.depth_complexity) fragments += c;
  EXPECT_EQ(static_cast<double>(fragments), one.counters.get("visibility/fragments"));
}

}  // namespace
}  // namespace cgw
