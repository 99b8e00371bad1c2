// The scanline algorithms (`scanline-zbuffer`, `scanline`) and their shared tables. Oracles that
// do not use the tables: RasterEdge::first_pixel_right_of() and covered_spans() for the tables,
// raycast (the reference) for the id buffers, counts made by hand for the counters.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <iostream>
#include <numbers>
#include <random>
#include <set>
#include <utility>

#include "pipeline/screen_scene.h"
#include "scene/scene_loader.h"
#include "test_scenes.h"
#include "visibility/registry.h"
#include "visibility/run.h"
#include "visibility/scanline_tables.h"

namespace cgw {
namespace {

const std::filesystem::path kScenes = std::filesystem::path(CGW_SOURCE_DIR) / "scenes";
const char* const kAlgorithms[] = {"scanline-zbuffer", "scanline"};

VisibilityRun run_named(const std::string& name, const ScreenScene& screen,
                        Trace* trace = nullptr) {
  return run_visibility(VisibilityRegistry::instance().get(name), {}, screen, 1, trace);
}

// A polygon given in window pixels (y down) on the plane z = z0 + a (x - cx) + b (y - cy).
struct WindowPlane {
  double z0 = 0.0, a = 0.0, b = 0.0, cx = 0.0, cy = 0.0;
};

void add_tilted(Scene& s, const std::vector<glm::dvec2>& window, const WindowPlane& plane) {
  Polygon p;
  p.id = static_cast<PolygonId>(s.polygons.size() + 1);
  for (const glm::dvec2& w : window) {
    const double z = plane.z0 + plane.a * (w.x - plane.cx) + plane.b * (w.y - plane.cy);
    p.vertices.push_back({w.x, s.image.height - w.y, z});
  }
  s.polygons.push_back(p);
}

// 3 to `max_vertices` vertices at sorted random angles round a centre: simple, often concave.
std::vector<glm::dvec2> random_star(std::mt19937& rng, int w, int h, int vertices) {
  std::uniform_real_distribution<double> cx(-0.2 * w, 1.2 * w), cy(-0.2 * h, 1.2 * h);
  std::uniform_real_distribution<double> radius(0.5, 0.6 * std::max(w, h));
  std::uniform_real_distribution<double> angle(0.0, 2.0 * std::numbers::pi);
  std::vector<double> angles;
  for (int k = 0; k < vertices; ++k) angles.push_back(angle(rng));
  std::sort(angles.begin(), angles.end());
  const glm::dvec2 c{cx(rng), cy(rng)};
  std::vector<glm::dvec2> out;
  for (double t : angles) {
    const double r = radius(rng);
    out.push_back(c + r * glm::dvec2{std::cos(t), std::sin(t)});
  }
  return out;
}

// Overlapping, interpenetrating triangles and quads; a third of the scenes in perspective.
Scene random_scene(std::mt19937& rng, int w, int h, int polygons, bool perspective) {
  Scene s = test::pixel_scene(w, h);
  if (perspective) {
    constexpr double kEyeDistance = 40.0;
    s.camera.projection = Projection::perspective;
    s.camera.eye.z = kEyeDistance;
    s.camera.fovy_deg = 2.0 * std::atan(0.5 * h / kEyeDistance) * 180.0 / std::numbers::pi;
  }
  std::uniform_real_distribution<double> depth(-4.0, 4.0), slope(-0.4, 0.4);
  for (int k = 0; k < polygons; ++k) {
    const std::vector<glm::dvec2> v = random_star(rng, w, h, 3 + static_cast<int>(rng() % 2));
    add_tilted(s, v, {depth(rng), slope(rng), slope(rng), w / 2.0, h / 2.0});
  }
  return s;
}

// --- The tables ------------------------------------------------------------------------------

TEST(ScanlineZBuffer, IncrementalEdgeCrossingsEqualTheExactOnesOnEveryRow) {
  std::mt19937 rng(11);
  constexpr int kRows = 300;
  std::uniform_int_distribution<std::int64_t> x(-50 * kSubpixelSteps, 400 * kSubpixelSteps);
  std::uniform_int_distribution<std::int64_t> y(-5 * kSubpixelSteps, kRows * kSubpixelSteps);
  int rows_checked = 0;
  for (int trial = 0; trial < 2000; ++trial) {
    FixedPoint a{x(rng), y(rng)}, b{x(rng), y(rng)};
    if (trial % 5 == 0) b.x = a.x;                                             // vertical
    if (trial % 7 == 0) b.y = a.y + 1 + static_cast<std::int64_t>(rng() % 3);  // nearly flat
    if (a.y == b.y) continue;
    const RasterEdge e = a.y < b.y ? RasterEdge{a, b} : RasterEdge{b, a};
    const RowRange rows = rows_spanned(e, kRows);
    if (rows.empty()) continue;
    EdgeCrossing c = EdgeCrossing::at_row(e, rows.begin);
    const std::int64_t denominator = kSubpixelSteps * (e.bottom.y - e.top.y);
    for (int j = rows.begin; j < rows.end; ++j, c.step_to_next_row()) {
      ASSERT_TRUE(e.spans_row(sample_row_y(j)));
      ASSERT_EQ(c.first_pixel(), e.first_pixel_right_of(sample_row_y(j)))
          << "trial " << trial << " row " << j;
      ASSERT_GE(c.remainder(), 0);
      ASSERT_LT(c.remainder(), denominator);
      ++rows_checked;
    }
    // The range is exactly the spanned rows: the rows just outside it are not spanned.
    if (rows.begin > 0) {
      EXPECT_FALSE(e.spans_row(sample_row_y(rows.begin - 1)));
    }
    if (rows.end < kRows) {
      EXPECT_FALSE(e.spans_row(sample_row_y(rows.end)));
    }
  }
  EXPECT_GT(rows_checked, 50'000);
}

// Walks the tables down the rows of `screen`, calling check(j, tables) on each.
template <typename Check>
void walk_rows(const ScreenScene& screen, Check check) {
  ScanlineTables tables(screen);
  for (int j = 0; j < screen.height(); ++j) {
    tables.advance_to(j);
    check(j, tables);
  }
}

TEST(ScanlineTables, PairedActiveEdgesGiveCoveredSpansOnEveryRowOfRandomConcavePolygons) {
  std::mt19937 rng(23);
  std::vector<PixelSpan> expected, got;
  std::vector<std::int64_t> scratch;
  int rows_with_spans = 0;
  for (int trial = 0; trial < 200; ++trial) {
    Scene s = test::pixel_scene(37, 29);
    add_tilted(s, random_star(rng, 37, 29, 3 + trial % 9), {});
    const ScreenScene screen = build_screen_scene(s);
    if (screen.polygons.empty()) continue;
    const ScreenPolygon& poly = screen.polygons[0];
    walk_rows(screen, [&](int j, ScanlineTables& tables) {
      tables.active_edges.sort_by_polygon_then_crossing();
      got.clear();
      pair_crossings(tables.active_edges.entries(), screen.width(), got);
      expected.clear();
      covered_spans(poly.edges, j, screen.width(), expected, scratch);
      ASSERT_EQ(got.size(), expected.size()) << "trial " << trial << " row " << j;
      for (std::size_t k = 0; k < got.size(); ++k) {
        EXPECT_EQ(got[k].begin, expected[k].begin) << "trial " << trial << " row " << j;
        EXPECT_EQ(got[k].end, expected[k].end) << "trial " << trial << " row " << j;
      }
      rows_with_spans += !got.empty();
    });
  }
  EXPECT_GT(rows_with_spans, 1000);
}

TEST(ScanlineTables, AnEdgeIsActiveExactlyOnTheRowsItSpansWithItsExactCrossing) {
  std::mt19937 rng(5);
  for (int trial = 0; trial < 40; ++trial) {
    const ScreenScene screen = build_screen_scene(random_scene(rng, 37, 29, 6, trial % 3 == 0));
    walk_rows(screen, [&](int j, const ScanlineTables& tables) {
      const std::int64_t row_y = sample_row_y(j);
      std::set<std::pair<std::uint32_t, std::uint32_t>> expected, got;
      for (std::size_t p = 0; p < screen.polygons.size(); ++p) {
        const auto& edges = screen.polygons[p].edges;
        for (std::size_t e = 0; e < edges.size(); ++e) {
          if (edges[e].spans_row(row_y)) expected.insert({p, e});
        }
      }
      for (const ActiveEdge& a : tables.active_edges.entries()) {
        EXPECT_TRUE(got.insert({a.polygon, a.edge}).second) << "an edge is in the AET twice";
        EXPECT_EQ(a.crossing.first_pixel(),
                  screen.polygons[a.polygon].edges[a.edge].first_pixel_right_of(row_y));
      }
      EXPECT_EQ(got, expected) << "trial " << trial << " row " << j;
    });
  }
}

TEST(ScanlineTables, APolygonIsActiveExactlyOnTheRowsItsEdgesCross) {
  std::mt19937 rng(6);
  for (int trial = 0; trial < 40; ++trial) {
    const ScreenScene screen = build_screen_scene(random_scene(rng, 29, 37, 6, trial % 3 == 1));
    walk_rows(screen, [&](int j, const ScanlineTables& tables) {
      std::set<PolygonId> expected, got;
      for (const ScreenPolygon& p : screen.polygons) {
        for (const RasterEdge& e : p.edges) {
          if (e.spans_row(sample_row_y(j))) expected.insert(p.id);
        }
      }
      for (const PolygonRecord& r : tables.active_polygons.entries()) {
        EXPECT_TRUE(got.insert(r.id).second) << "a polygon is in the APT twice";
      }
      EXPECT_EQ(got, expected) << "trial " << trial << " row " << j;
    });
  }
}

TEST(ScanlineTables, HorizontalEdgesNeverEnterTheEdgeTables) {
  const ScreenScene screen = build_screen_scene(load_scene(kScenes / "scanline_vertices.json"));
  // Per polygon, the edges of its outline that are not horizontal: trapezoid 2 of 4, diamond 4,
  // crown 6 of 7, quad 2 of 4, triangle 3.
  const std::vector<std::size_t> slanted{2, 4, 6, 2, 3};
  std::vector<std::size_t> in_table(screen.polygons.size(), 0);
  const EdgeClassificationTable edge_table(screen);
  for (const EdgeRecord& r : edge_table.all()) ++in_table[r.polygon];
  EXPECT_EQ(in_table, slanted);
  std::size_t active = 0;
  walk_rows(screen, [&](int, const ScanlineTables& tables) {
    for (const ActiveEdge& a : tables.active_edges.entries()) {
      const RasterEdge& e = screen.polygons[a.polygon].edges[a.edge];
      EXPECT_NE(e.top.y, e.bottom.y);
      ++active;
    }
  });
  EXPECT_GT(active, 0u);
}

TEST(ScanlineTables, RowsOfTheTrapezoidStartOnItsTopEdgeAndStopBeforeItsBottomEdge) {
  // Top edge on sample row 2 (inside, half-open), bottom edge on sample row 9 (outside).
  const ScreenScene screen = build_screen_scene(load_scene(kScenes / "scanline_vertices.json"));
  const PolygonClassificationTable polygons(screen, EdgeClassificationTable(screen));
  ASSERT_EQ(polygons.starting_at(2).size(), 1u);
  EXPECT_EQ(polygons.starting_at(2)[0].id, 1u);
  EXPECT_EQ(polygons.starting_at(2)[0].rows.end, 9);
}

// --- Depth by increments -----------------------------------------------------------------------

TEST(ScanlineZBuffer, ReanchoredSpanDepthsStayWithinRoundingOfThePlane) {
  // On the default scene's own spans, and on random steep planes across a wide image: the depth
  // stepped along each span from its re-anchored start, against the plane evaluated directly.
  // For comparison the textbook's line-to-line increment (z of the row start += dzdy, never
  // re-anchored) is measured on the same pixels: its error adds the rows' steps to the span's,
  // while a re-anchored span starts with none.
  double anchored_drift = 0.0, anchored_vs_bound = 0.0, line_to_line_drift = 0.0;
  const ScreenScene screen = build_screen_scene(load_scene(kScenes / "default.json"));
  std::vector<PixelSpan> spans;
  std::vector<std::int64_t> scratch;
  for (const ScreenPolygon& poly : screen.polygons) {
    const double bound = depth_error_bound(poly.depth, screen.width(), screen.height());
    double row_start = poly.depth.at_pixel_centre(0, poly.row_begin);
    for (int j = poly.row_begin; j < poly.row_end; ++j, row_start += poly.depth.dzdy) {
      spans.clear();
      covered_spans(poly.edges, j, screen.width(), spans, scratch);
      for (const PixelSpan& span : spans) {
        SpanDepth z(poly.depth, span.begin, j);
        double unanchored = row_start + poly.depth.dzdx * span.begin;
        for (int i = span.begin; i < span.end; ++i, z.step(), unanchored += poly.depth.dzdx) {
          const double exact = poly.depth.at_pixel_centre(i, j);
          anchored_drift = std::max(anchored_drift, std::abs(z.z() - exact));
          anchored_vs_bound = std::max(anchored_vs_bound, std::abs(z.z() - exact) / bound);
          line_to_line_drift = std::max(line_to_line_drift, std::abs(unanchored - exact));
        }
      }
    }
  }
  std::mt19937 rng(3);
  constexpr int kWide = 4096, kRowStride = 256;
  // Depth changes by up to 1 across the image, as a steep polygon's does.
  std::uniform_real_distribution<double> steep(-1.0 / kWide, 1.0 / kWide), offset(0.0, 1.0);
  double wide_drift = 0.0, wide_line_to_line = 0.0, line_to_line_at_start = 0.0;
  for (int trial = 0; trial < 50; ++trial) {
    const DepthPlane plane{steep(rng), steep(rng), offset(rng)};
    const double bound = depth_error_bound(plane, kWide, kWide);
    double row_start = plane.at_pixel_centre(0, 0);
    for (int j = 0; j < kWide; ++j, row_start += plane.dzdy) {
      if (j % kRowStride != kRowStride - 1) continue;
      SpanDepth z(plane, 0, j);
      double unanchored = row_start;
      for (int i = 0; i < kWide; ++i, z.step(), unanchored += plane.dzdx) {
        const double exact = plane.at_pixel_centre(i, j);
        wide_drift = std::max(wide_drift, std::abs(z.z() - exact));
        wide_line_to_line = std::max(wide_line_to_line, std::abs(unanchored - exact));
        if (i == 0)
          line_to_line_at_start = std::max(line_to_line_at_start, std::abs(unanchored - exact));
        ASSERT_LE(std::abs(z.z() - exact), bound);
      }
    }
  }
  RecordProperty("anchored_drift_default_scene", std::to_string(anchored_drift));
  std::cout << "[ drift    ] default.json: re-anchored " << anchored_drift << " ("
            << anchored_vs_bound << " of the bound), line-to-line " << line_to_line_drift
            << "; 4096x4096: re-anchored " << wide_drift << ", line-to-line " << wide_line_to_line
            << " (at the row starts " << line_to_line_at_start << ")\n";
  EXPECT_LE(anchored_drift, 1e-14);
  EXPECT_LT(anchored_vs_bound, 1.0);
  EXPECT_LE(wide_drift, 1e-12);
  EXPECT_GE(line_to_line_drift, anchored_drift);
  EXPECT_GT(line_to_line_at_start, 0.0);  // where a re-anchored span has no error at all
}

// --- Counters ----------------------------------------------------------------------------------

TEST(ScanlineZBuffer, CountersOnAFiveByFiveSquareAreTheHandCountedOnes) {
  Scene s = test::pixel_scene(10, 10);
  test::add_window_polygon(s, {{2, 2}, {7, 2}, {7, 7}, {2, 7}});
  const CounterSet c = run_named("scanline-zbuffer", build_screen_scene(s)).frame.counters;
  EXPECT_EQ(c.get("visibility/spans"), 5.0);  // one per row 2..6
  EXPECT_EQ(c.get("visibility/fragments"), 25.0);
  EXPECT_EQ(c.get("visibility/depth_writes"), 25.0);
  EXPECT_EQ(c.get("visibility/depth_evaluations"), 5.0);  // one anchor per span, no ties
  EXPECT_EQ(c.get("visibility/active_edges_max"), 2.0);   // left and right; top and bottom are flat
  EXPECT_EQ(c.get("visibility/active_edges_mean"), 2.0);
  EXPECT_EQ(c.get("visibility/active_polygons_max"), 1.0);
  EXPECT_GT(c.get("visibility/memory_bytes"), 10 * sizeof(double));  // at least the line buffer
}

TEST(Scanline, CountersOnAFiveByFiveSquareAreTheHandCountedOnes) {
  Scene s = test::pixel_scene(10, 10);
  test::add_window_polygon(s, {{2, 2}, {7, 2}, {7, 7}, {2, 7}});
  const CounterSet c = run_named("scanline", build_screen_scene(s)).frame.counters;
  EXPECT_EQ(c.get("visibility/intervals"), 5.0);          // [2, 7) on rows 2..6
  EXPECT_EQ(c.get("visibility/depth_comparisons"), 0.0);  // one polygon: nothing to compare
  EXPECT_EQ(c.get("visibility/penetration_splits"), 0.0);
  EXPECT_EQ(c.get("visibility/active_edges_max"), 2.0);
  EXPECT_EQ(c.get("visibility/pixels_covered"), 25.0);
}

TEST(Scanline, CountersOnTwoOverlappingSquaresAreTheHandCountedOnes) {
  // A = [2,7)^2 behind, B = [4,9)^2 in front. Rows 2-3: A alone (1 interval each); rows 4-6:
  // [2,4) A, [4,7) A and B, [7,9) B (3 each); rows 7-8: B alone. 2 + 9 + 2 = 13 intervals.
  // On the shared interval: nearest at each end (1 + 1) and B's margin at both ends (2).
  Scene s = test::pixel_scene(10, 10);
  test::add_window_polygon(s, {{2, 2}, {7, 2}, {7, 7}, {2, 7}}, 0.0);
  test::add_window_polygon(s, {{4, 4}, {9, 4}, {9, 9}, {4, 9}}, 1.0);
  const ScreenScene screen = build_screen_scene(s);
  const VisibilityFrame f = run_named("scanline", screen).frame;
  EXPECT_EQ(f.counters.get("visibility/intervals"), 13.0);
  EXPECT_EQ(f.counters.get("visibility/depth_comparisons"), 3 * 4.0);
  EXPECT_EQ(f.counters.get("visibility/penetration_splits"), 0.0);
  EXPECT_EQ(f.counters.get("visibility/active_edges_max"), 4.0);
  EXPECT_EQ(f.ids[f.index(5, 5)], 2u);
  EXPECT_EQ(f.depth_complexity[f.index(5, 5)], 2u);
  const CounterSet z = run_named("scanline-zbuffer", screen).frame.counters;
  EXPECT_EQ(z.get("visibility/spans"), 10.0);
  EXPECT_EQ(z.get("visibility/fragments"), 50.0);
  EXPECT_EQ(z.get("visibility/depth_writes"), 50.0);  // A first (lower id), B nearer everywhere
  EXPECT_EQ(z.get("visibility/active_polygons_max"), 2.0);
  EXPECT_EQ(z.get("visibility/active_edges_mean"), (2 * 2 + 3 * 4 + 2 * 2) / 7.0);
}

// --- Against the reference ---------------------------------------------------------------------

void expect_matches_reference(const ScreenScene& screen, const std::string& what) {
  const VisibilityFrame ref = run_named("raycast", screen).frame;
  for (const char* name : kAlgorithms) {
    const VisibilityFrame f = run_named(name, screen).frame;
    ASSERT_EQ(f.ids.size(), ref.ids.size());
    std::size_t differing = 0, complexity_differing = 0;
    for (std::size_t k = 0; k < f.ids.size(); ++k) {
      differing += f.ids[k] != ref.ids[k];
      complexity_differing += f.depth_complexity[k] != ref.depth_complexity[k];
      if (f.ids[k] == ref.ids[k] && ref.ids[k] != kBackgroundId) {
        EXPECT_NEAR(f.depth[k], ref.depth[k], 1e-5) << name << " on " << what;
      }
    }
    EXPECT_EQ(differing, 0u) << name << " on " << what;
    EXPECT_EQ(complexity_differing, 0u) << name << " on " << what;
  }
}

TEST(ScanlineAlgorithms, MatchTheReferenceOnTheScanlineVerticesScene) {
  expect_matches_reference(build_screen_scene(load_scene(kScenes / "scanline_vertices.json")),
                           "scanline_vertices.json");
}

TEST(ScanlineAlgorithms, MatchTheReferenceOnThreeHundredRandomInterpenetratingScenes) {
  std::mt19937 rng(2024);
  const std::pair<int, int> sizes[] = {{37, 29}, {29, 37}, {16, 16}, {53, 31}, {7, 5}, {1, 9}};
  for (int trial = 0; trial < 300; ++trial) {
    const auto [w, h] = sizes[trial % std::size(sizes)];
    const int polygons = 3 + static_cast<int>(rng() % 6);
    const Scene s = random_scene(rng, w, h, polygons, trial % 3 == 2);
    expect_matches_reference(build_screen_scene(s), "random scene " + std::to_string(trial));
    if (HasFailure()) break;  // one failing scene says enough
  }
}

TEST(ScanlineAlgorithms, CoplanarOverlapsAreDecidedAsTheReferenceDecidesThem) {
  // Same plane: every depth in the overlap is a near tie, decided the reference's way.
  Scene s = test::pixel_scene(23, 17);
  const WindowPlane plane{0.5, 0.13, -0.07, 11.0, 8.0};
  add_tilted(s, {{1.3, 1.1}, {20.2, 2.4}, {14.9, 15.6}}, plane);
  add_tilted(s, {{3.1, 14.2}, {6.4, 0.7}, {22.5, 9.9}, {12.2, 16.3}}, plane);
  const ScreenScene screen = build_screen_scene(s);
  expect_matches_reference(screen, "tilted coplanar overlap");
  EXPECT_GT(run_named("scanline-zbuffer", screen).frame.counters.get("visibility/near_ties"), 30.0);
}

TEST(ScanlineAlgorithms, ExactlyEqualDepthsGoToTheLowerIdAtEveryPixel) {
  // Facing the camera at the same depth, on dyadic coordinates: planes and ray distances are
  // bit-identical, so every pixel of the overlap is a true tie.
  Scene s = test::pixel_scene(23, 17);
  test::add_window_polygon(s, {{1.25, 1.5}, {20.5, 2.25}, {15, 15.75}}, 0.5);
  test::add_window_polygon(s, {{3, 14.25}, {6.5, 0.75}, {22.5, 10}, {12.25, 16.5}}, 0.5);
  const ScreenScene screen = build_screen_scene(s);
  expect_matches_reference(screen, "equal depths");
  for (const char* name : kAlgorithms) {
    const VisibilityFrame f = run_named(name, screen).frame;
    int shared = 0;
    for (std::size_t k = 0; k < f.ids.size(); ++k) {
      if (f.depth_complexity[k] != 2) continue;
      EXPECT_EQ(f.ids[k], 1u) << name << " pixel " << k;
      ++shared;
    }
    EXPECT_GT(shared, 30) << name;
  }
}

TEST(ScanlineAlgorithms, ATrueTieAtAPixelCentreGoesToTheLowerIdAsInTheReference) {
  // scenes/warnock_surrounder.json: the two planes meet exactly at the centre of pixel (33, 33)
  // (both at world z = 0.12); their window depths differ there only by rounding.
  const ScreenScene screen = build_screen_scene(load_scene(kScenes / "warnock_surrounder.json"));
  expect_matches_reference(screen, "warnock_surrounder.json");
  for (const char* name : kAlgorithms) {
    const VisibilityFrame f = run_named(name, screen).frame;
    EXPECT_EQ(f.ids[f.index(33, 33)], 1u) << name;
  }
}

TEST(Scanline, SplitsIntervalsWherePolygonsPenetrate) {
  // Two quads through each other, tilted opposite ways in x: on each row they cross once.
  Scene s = test::pixel_scene(31, 21);
  add_tilted(s, {{2.2, 2.6}, {28.7, 3.1}, {27.9, 18.4}, {3.3, 17.8}}, {0.0, 0.2, 0.0, 15, 10});
  add_tilted(s, {{1.4, 4.2}, {29.6, 1.9}, {29.1, 19.3}, {2.1, 16.6}}, {0.3, -0.17, 0.05, 15, 10});
  const ScreenScene screen = build_screen_scene(s);
  const VisibilityFrame f = run_named("scanline", screen).frame;
  EXPECT_GE(f.counters.get("visibility/penetration_splits"), 14.0);  // at least once per row
  expect_matches_reference(screen, "penetrating quads");
  // Both are visible on every row they share.
  for (int j = 5; j < 16; ++j) {
    std::set<PolygonId> seen;
    for (int i = 0; i < f.width; ++i) seen.insert(f.ids[f.index(i, j)]);
    EXPECT_TRUE(seen.count(1) && seen.count(2)) << "row " << j;
  }
  const ScreenScene vertices = build_screen_scene(load_scene(kScenes / "scanline_vertices.json"));
  EXPECT_GT(run_named("scanline", vertices).frame.counters.get("visibility/penetration_splits"),
            0.0);
}

// --- Traces ------------------------------------------------------------------------------------

TEST(ScanlineAlgorithms, TracesHaveOneScanlineStepPerRowWithItsActiveEdges) {
  const ScreenScene screen = build_screen_scene(load_scene(kScenes / "scanline_vertices.json"));
  for (const char* name : kAlgorithms) {
    Trace trace;
    run_named(name, screen, &trace);
    int rows = 0, rows_with_edges = 0, intervals = 0, split_parts = 0;
    for (const auto& event : trace.events()) {
      if (event["step"] == "interval") {
        ++intervals;
        split_parts += event["split"].get<bool>();
        EXPECT_LT(event["x0"].get<int>(), event["x1"].get<int>());
        EXPECT_FALSE(event["covering"].empty());
        continue;
      }
      ASSERT_EQ(event["step"], "scanline");
      EXPECT_EQ(event["y"], rows) << name;
      const int j = rows++;
      const auto& edges = event["active_edges"];
      EXPECT_EQ(edges.size(), event["active_edge_count"].get<std::size_t>());
      EXPECT_EQ(edges.size() % 2, 0u) << "each polygon crosses a row an even number of times";
      rows_with_edges += !edges.empty();
      for (const auto& e : edges) {
        const double x = e["x"];
        const double first = e["first_pixel"];
        // The first pixel whose centre is at or right of the crossing.
        EXPECT_GE(first + 0.5, x - 1e-9) << name << " row " << j;
        EXPECT_LT(first - 0.5, x + 1e-9) << name << " row " << j;
      }
      EXPECT_LE(event["active_polygons"].size(), kTraceListCap);
    }
    EXPECT_EQ(rows, screen.height()) << name;
    EXPECT_GE(rows_with_edges, 20) << name;
    if (std::string(name) == "scanline") {
      EXPECT_GT(intervals, rows_with_edges);
      EXPECT_GT(split_parts, 0);
    } else {
      EXPECT_EQ(intervals, 0);
    }
  }
}

}  // namespace
}  // namespace cgw
