// The shared sampling rule: pixel centres, top-left fill, exact shared edges.
#include "raster/sampling.h"

#include <gtest/gtest.h>

#include <optional>
#include <random>

#include "pipeline/screen_scene.h"
#include "raster/edge_stepper.h"
#include "raster/integer_math.h"
#include "test_scenes.h"
#include "visibility/registry.h"
#include "visibility/run.h"

namespace cgw {
namespace {

std::vector<FixedPoint> snapped(const std::vector<glm::dvec2>& v) {
  std::vector<FixedPoint> out;
  for (const auto& p : v) out.push_back(snap_to_grid(p.x, p.y));
  return out;
}

int count_covered(const std::vector<FixedPoint>& poly, int w, int h) {
  const auto edges = make_raster_edges(poly);
  int n = 0;
  for (int j = 0; j < h; ++j)
    for (int i = 0; i < w; ++i) n += covers_sample(edges, i, j);
  return n;
}

TEST(FillRule, PixelAlignedSquareCoversExactlyItsArea) {
  EXPECT_EQ(count_covered(snapped({{2, 2}, {7, 2}, {7, 7}, {2, 7}}), 10, 10), 25);
}

TEST(FillRule, TopAndLeftEdgesAreInsideBottomAndRightAreNot) {
  // Square with its edges through pixel centres: [1.5, 4.5] x [1.5, 4.5].
  const auto edges = make_raster_edges(snapped({{1.5, 1.5}, {4.5, 1.5}, {4.5, 4.5}, {1.5, 4.5}}));
  EXPECT_TRUE(covers_sample(edges, 1, 1));   // top-left corner sample, on top and left edges
  EXPECT_TRUE(covers_sample(edges, 3, 1));   // on the top edge
  EXPECT_TRUE(covers_sample(edges, 1, 3));   // on the left edge
  EXPECT_FALSE(covers_sample(edges, 4, 2));  // on the right edge
  EXPECT_FALSE(covers_sample(edges, 2, 4));  // on the bottom edge
  EXPECT_EQ(count_covered(snapped({{1.5, 1.5}, {4.5, 1.5}, {4.5, 4.5}, {1.5, 4.5}}), 8, 8), 9);
}

TEST(FillRule, WindingDoesNotChangeCoverage) {
  const std::vector<glm::dvec2> cw{{0.3, 0.7}, {6.2, 1.1}, {3.9, 5.8}};
  const std::vector<glm::dvec2> ccw{cw[2], cw[1], cw[0]};
  const auto a = make_raster_edges(snapped(cw)), b = make_raster_edges(snapped(ccw));
  for (int j = 0; j < 8; ++j)
    for (int i = 0; i < 8; ++i) EXPECT_EQ(covers_sample(a, i, j), covers_sample(b, i, j));
}

TEST(FillRule, SquareSplitOnItsDiagonalCoversEachOfItsPixelsOnce) {
  // The diagonal from (2,2) to (7,7) runs through the centres of 5 pixels: each goes to one side.
  const auto upper = make_raster_edges(snapped({{2, 2}, {7, 2}, {7, 7}}));
  const auto lower = make_raster_edges(snapped({{2, 2}, {7, 7}, {2, 7}}));
  int total = 0;
  for (int j = 0; j < 10; ++j) {
    for (int i = 0; i < 10; ++i) {
      const int n = covers_sample(upper, i, j) + covers_sample(lower, i, j);
      EXPECT_LE(n, 1) << "pixel " << i << "," << j << " covered twice";
      total += n;
    }
  }
  EXPECT_EQ(total, 25);
}

TEST(FillRule, SpansAgreeWithThePointTestOnRandomConcavePolygons) {
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> coord(-3.0, 23.0);
  std::vector<PixelSpan> spans;
  std::vector<std::int64_t> scratch;
  for (int trial = 0; trial < 200; ++trial) {
    std::vector<glm::dvec2> v;
    const int n = 3 + trial % 6;
    for (int k = 0; k < n; ++k) v.push_back({coord(rng), coord(rng)});
    const auto edges = make_raster_edges(snapped(v));
    for (int j = 0; j < 20; ++j) {
      spans.clear();
      covered_spans(edges, j, 20, spans, scratch);
      std::vector<bool> from_spans(20, false);
      for (const PixelSpan& s : spans)
        for (int i = s.begin; i < s.end; ++i) from_spans[static_cast<std::size_t>(i)] = true;
      for (int i = 0; i < 20; ++i) {
        ASSERT_EQ(from_spans[static_cast<std::size_t>(i)], covers_sample(edges, i, j))
            << "trial " << trial << " pixel " << i << "," << j;
      }
    }
  }
}

TEST(FillRule, TriangleFanAroundAnInteriorPointWritesEveryPixelExactlyOnce) {
  Scene s = test::pixel_scene(24, 24);
  const glm::dvec2 centre{11.5, 12.5};  // on a pixel centre: the hardest place for a shared vertex
  const std::vector<glm::dvec2> ring{{3, 3},   {12, 1.5},  {21, 4},   {22.5, 12.5},
                                     {20, 21}, {11.5, 22}, {2.5, 20}, {1.5, 12.5}};
  for (std::size_t k = 0; k < ring.size(); ++k) {
    test::add_window_polygon(s, {centre, ring[k], ring[(k + 1) % ring.size()]});
  }
  const ScreenScene screen = build_screen_scene(s);
  for (const VisibilityAlgorithmInfo& info : VisibilityRegistry::instance().all()) {
    const VisibilityRun run = run_visibility(info, {}, screen);
    std::uint64_t covered = 0;
    for (std::uint32_t c : run.frame.depth_complexity) {
      EXPECT_LE(c, 1u) << info.name;
      covered += c;
    }
    // The fan's union is the ring polygon: same coverage, counted once.
    Scene whole = test::pixel_scene(24, 24);
    test::add_window_polygon(whole, ring);
    const VisibilityRun ring_run = run_visibility(info, {}, build_screen_scene(whole));
    std::uint64_t ring_covered = 0;
    for (std::uint32_t c : ring_run.frame.depth_complexity) ring_covered += c;
    EXPECT_EQ(covered, ring_covered) << info.name;
  }
}

}  // namespace
}  // namespace cgw

namespace cgw {
namespace {

TEST(FillRule, SpanWalkerStepsToTheSameSpansAsCoveredSpansFromAnyFirstRow) {
  std::mt19937 rng(11);
  std::uniform_real_distribution<double> coord(-5.0, 45.0);
  std::vector<PixelSpan> walked, direct;
  std::vector<std::int64_t> scratch;
  for (int trial = 0; trial < 300; ++trial) {
    std::vector<FixedPoint> poly;
    for (int k = 0; k < 3 + trial % 7; ++k) poly.push_back(snap_to_grid(coord(rng), coord(rng)));
    const auto edges = make_raster_edges(poly);
    const int first_row = trial % 13;
    PolygonSpanWalker walker(edges, first_row, 40);
    for (int j = first_row; j < 40; ++j) {
      walked.clear();
      direct.clear();
      walker.next_row(j, 40, walked);
      covered_spans(edges, j, 40, direct, scratch);
      ASSERT_EQ(walked.size(), direct.size()) << "trial " << trial << " row " << j;
      for (std::size_t k = 0; k < walked.size(); ++k) {
        ASSERT_EQ(walked[k].begin, direct[k].begin);
        ASSERT_EQ(walked[k].end, direct[k].end);
      }
    }
  }
}

}  // namespace
}  // namespace cgw

namespace cgw {
namespace {

TEST(FillRule, SmallPolygonWalkerGivesTheGeneralWalkersSpansOnTrianglesAndSnappedSlivers) {
  // Triangles (three edges, or two with a horizontal one), slivers on the grid, vertices on
  // sample rows and partly outside the image; the one-span walker must give exactly the list
  // walker's single span on every row, from any first row. Every triangle takes its paired
  // walk; two of a triangle's three edges alone (not a closed polygon) take the other one.
  std::mt19937 rng(23);
  std::uniform_real_distribution<double> coord(-5.0, 45.0);
  std::uniform_int_distribution<int> whole(-3, 43);
  std::vector<PixelSpan> walked;
  int rows_with_span = 0, horizontal_edged = 0, paired_with_rows = 0, unpaired_with_rows = 0,
      open_unpaired_with_rows = 0;
  // Walks both; `paired`: whether the small walker was paired, where the polygon had a span.
  const auto walk_both = [&](const std::vector<RasterEdge>& edges, int first_row, int trial,
                             std::optional<bool>& paired) {
    paired.reset();
    PolygonSpanWalker general(edges, first_row, 40);
    SmallPolygonSpanWalker small;
    small.reset(edges.data(), edges.size(), first_row, 40);
    const int spans_before = rows_with_span;
    for (int j = first_row; j < 40; ++j) {
      walked.clear();
      general.next_row(j, 40, walked);
      const PixelSpan span = small.next_row(j, 40);
      ASSERT_LE(walked.size(), 1u) << "trial " << trial << " row " << j;
      if (walked.empty()) {
        ASSERT_TRUE(span.empty()) << "trial " << trial << " row " << j;
      } else {
        ASSERT_EQ(span.begin, walked[0].begin) << "trial " << trial << " row " << j;
        ASSERT_EQ(span.end, walked[0].end) << "trial " << trial << " row " << j;
        ++rows_with_span;
      }
    }
    if (rows_with_span > spans_before) paired = small.paired();
  };
  for (int trial = 0; trial < 3000; ++trial) {
    std::vector<FixedPoint> tri;
    for (int k = 0; k < 3; ++k) {
      // A third on pixel-centre rows (ties), a third with a shared y (a horizontal edge).
      const double y = trial % 3 == 0 ? whole(rng) + 0.5 : coord(rng);
      tri.push_back(snap_to_grid(coord(rng), y));
    }
    if (trial % 3 == 1) tri[1].y = tri[0].y;
    if (trial % 5 == 0) tri[2] = {tri[0].x + 1, tri[0].y + 40 * kSubpixelSteps};  // a sliver
    const auto edges = make_raster_edges(tri);
    ASSERT_LE(edges.size(), SmallPolygonSpanWalker::kMaxEdges);
    horizontal_edged += edges.size() == 2;
    const int first_row = trial % 11;
    std::optional<bool> closed, open;
    walk_both(edges, first_row, trial, closed);
    paired_with_rows += closed == true;
    unpaired_with_rows += closed == false;  // none expected: checked below
    if (edges.size() == 3) {
      walk_both({edges[0], edges[1]}, first_row, trial, open);
      open_unpaired_with_rows += open == false;
    }
  }
  EXPECT_GT(rows_with_span, 10000);
  EXPECT_GT(horizontal_edged, 500);
  EXPECT_GT(paired_with_rows, 2500);
  EXPECT_EQ(unpaired_with_rows, 0);
  EXPECT_GT(open_unpaired_with_rows, 500);
}

TEST(Sampling, ThePerSampleEdgeTestEqualsTheCrossingIndexEverywhere) {
  // covers_sample() decides each sample with a multiplication, the span forms with the exact
  // crossing index (a division); the two must agree on every edge, sample and row, including
  // edges through sample centres and long edges across an 8192-pixel image.
  std::mt19937 rng(99);
  std::uniform_int_distribution<std::int64_t> coord(-64, 8192 * kSubpixelSteps);
  std::uniform_int_distribution<int> near(-3, 3);
  int checked = 0;
  for (int k = 0; k < 20000; ++k) {
    RasterEdge e{{coord(rng), coord(rng)}, {coord(rng), coord(rng)}};
    if (k % 4 == 0) {  // on the sample grid: ties on the edge
      e.top = {(e.top.x / kSubpixelSteps) * kSubpixelSteps + kSubpixelSteps / 2,
               (e.top.y / kSubpixelSteps) * kSubpixelSteps + kSubpixelSteps / 2};
      e.bottom = {e.top.x + near(rng) * kSubpixelSteps,
                  e.top.y + (1 + near(rng) + 3) * kSubpixelSteps};
    }
    if (e.top.y > e.bottom.y) std::swap(e.top, e.bottom);
    if (e.top.y == e.bottom.y) continue;
    for (int r = 0; r < 4; ++r) {
      const int j = static_cast<int>(floor_div(e.top.y, kSubpixelSteps)) + r;
      const std::int64_t row_y = sample_row_y(j);
      if (!e.spans_row(row_y)) continue;
      const std::int64_t first = e.first_pixel_right_of(row_y);
      for (std::int64_t i = first - 2; i <= first + 2; ++i) {
        ASSERT_EQ(e.sample_left_of_crossing(row_y, static_cast<int>(i)), i < first) << k;
        ++checked;
      }
    }
  }
  EXPECT_GT(checked, 20000);
}

}  // namespace
}  // namespace cgw
