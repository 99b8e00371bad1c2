// Perfect splits at the pixel centres (accel/sample_clipper.h): a polygon's bounds inside a
// cell never lose a pixel centre it covers there (against brute force over every pixel, with
// random cells and depth slabs, on both ways of clipping), a box of one pixel always holds a
// covered sample, and convexity on the grid is decided exactly.
#include "accel/sample_clipper.h"

#include <gtest/gtest.h>

#include <filesystem>
#include <random>

#include "accel/screen_ray_caster.h"
#include "measure/triangle_soup.h"
#include "scene/scene_loader.h"

namespace cgw {
namespace {

bool holds(const Aabb& box, double x, double y, double z) {
  return box.lo.x <= x && x <= box.hi.x && box.lo.y <= y && y <= box.hi.y && box.lo.z <= z &&
         z <= box.hi.z;
}

// Every covered pixel centre of polygon k inside `cell` (closed, depth included) lies in the
// clipped box; a box of one pixel is a covered one. Returns the samples found.
int expect_clip_keeps_every_sample(const ScreenScene& screen, const SampleClipper& clipper,
                                   std::uint32_t k, const Aabb& cell) {
  const ScreenPolygon& p = screen.polygons[k];
  const Aabb box = clipper.clip(k, window_box(p), cell);
  int samples = 0;
  for (int j = 0; j < screen.height(); ++j) {
    for (int i = 0; i < screen.width(); ++i) {
      const double x = i + 0.5, y = j + 0.5, z = p.depth.at_pixel_centre(i, j);
      if (!holds(cell, x, y, z) || !covers_sample(p.edges, i, j)) continue;
      ++samples;
      EXPECT_TRUE(holds(box, x, y, z)) << "polygon " << k << " loses pixel " << i << "," << j;
    }
  }
  if (!box.empty() && box.lo.x == box.hi.x && box.lo.y == box.hi.y) {
    EXPECT_TRUE(covers_sample(p.edges, static_cast<int>(box.lo.x), static_cast<int>(box.lo.y)))
        << "polygon " << k;
  }
  return samples;
}

Aabb random_cell(std::mt19937& rng, const ScreenPolygon& p, int width, int height) {
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  std::uniform_int_distribution<int> kind(0, 3);
  auto span = [&](double lo, double hi) {
    double a = lo + (hi - lo) * unit(rng), b = lo + (hi - lo) * unit(rng);
    if (a > b) std::swap(a, b);
    if (kind(rng) == 0) a = std::floor(a), b = std::ceil(b);  // on pixel boundaries
    if (kind(rng) == 0) a = std::floor(a) + 0.5;              // through a row of centres
    return std::pair{a, b};
  };
  const Aabb w = window_box(p);
  const auto [x0, x1] = span(w.lo.x - 2, w.hi.x + 2);
  const auto [y0, y1] = span(w.lo.y - 2, w.hi.y + 2);
  Aabb cell{{x0, y0, -1e30}, {x1, y1, 1e30}};
  if (kind(rng) != 0) {  // a depth slab across the polygon
    const auto [z0, z1] = span(w.lo.z, w.hi.z);
    cell.lo.z = z0, cell.hi.z = z1;
  }
  (void)width, (void)height;
  return cell;
}

void check_scene(const Scene& scene, int cells_per_polygon, std::uint32_t seed) {
  const ScreenScene screen = build_screen_scene(scene);
  const SampleClipper clipper(screen);
  std::mt19937 rng(seed);
  int samples = 0;
  for (std::uint32_t k = 0; k < screen.polygons.size(); ++k) {
    constexpr double kInf = std::numeric_limits<double>::infinity();
    samples += expect_clip_keeps_every_sample(screen, clipper, k,
                                              {{-kInf, -kInf, -kInf}, {kInf, kInf, kInf}});
    for (int c = 0; c < cells_per_polygon; ++c) {
      samples += expect_clip_keeps_every_sample(
          screen, clipper, k,
          random_cell(rng, screen.polygons[k], screen.width(), screen.height()));
    }
  }
  EXPECT_GT(samples, 100) << scene.source;
}

TEST(SampleClipper, NeverLosesACoveredSampleOfTheCellOnSmallTriangles) {
  // A few pixels each: clipped row by row.
  check_scene(make_triangle_soup(
                  {.triangles = 300, .width = 48, .height = 40, .depth_complexity = 3, .seed = 2}),
              20, 1);
}

TEST(SampleClipper, NeverLosesACoveredSampleOfTheCellOnLargeTrianglesAndNeedles) {
  // Over many rows: clipped as polygons (Sutherland-Hodgman), boxes of one pixel checked.
  check_scene(
      make_triangle_soup(
          {.triangles = 40, .width = 64, .height = 64, .pixels_per_triangle = 300, .seed = 3}),
      60, 2);
  Scene needles = make_triangle_soup(
      {.triangles = 60, .width = 64, .height = 64, .pixels_per_triangle = 40, .seed = 4});
  for (Polygon& p : needles.polygons) {  // squash each triangle into a needle across many rows
    const glm::dvec3 c = (p.vertices[0] + p.vertices[1] + p.vertices[2]) / 3.0;
    for (glm::dvec3& v : p.vertices)
      v = c + glm::dvec3(0.05 * (v.x - c.x), 6.0 * (v.y - c.y), v.z - c.z);
  }
  check_scene(needles, 60, 3);
}

TEST(SampleClipper, NeverLosesACoveredSampleOfConcaveAndClippedPolygons) {
  const std::filesystem::path scenes = std::filesystem::path(CGW_SOURCE_DIR) / "scenes";
  for (const char* name : {"concave.json", "near_plane_crossing.json", "slivers.json"}) {
    Scene scene = load_scene(scenes / name);
    scene.image.width = 64, scene.image.height = 48;
    check_scene(scene, 30, 4);
  }
}

TEST(SampleClipper, APolygonThatCoversNoPixelCentreHasNoBounds) {
  // A triangle inside one pixel, away from its centre.
  ScreenScene screen =
      build_screen_scene(make_triangle_soup({.triangles = 1, .width = 8, .height = 8, .seed = 1}));
  ScreenPolygon& p = screen.polygons.at(0);
  p.fixed = {{2 * kSubpixelSteps + 10, 2 * kSubpixelSteps + 10},
             {2 * kSubpixelSteps + 60, 2 * kSubpixelSteps + 10},
             {2 * kSubpixelSteps + 10, 2 * kSubpixelSteps + 60}};
  p.edges = make_raster_edges(p.fixed);
  p.col_begin = 2, p.col_end = 3, p.row_begin = 2, p.row_end = 3;
  const SampleClipper clipper(screen);
  EXPECT_TRUE(clipper.samples_bounds(0).empty());
}

TEST(SampleClipper, ConvexityOnTheGridIsExact) {
  auto grid = [](std::vector<std::pair<int, int>> v) {
    std::vector<FixedPoint> out;
    for (auto [x, y] : v) out.push_back({x * kSubpixelSteps, y * kSubpixelSteps});
    return out;
  };
  EXPECT_TRUE(convex_on_grid(grid({{0, 0}, {4, 0}, {0, 3}})));
  EXPECT_TRUE(convex_on_grid(grid({{0, 0}, {4, 0}, {4, 4}, {0, 4}})));
  EXPECT_TRUE(convex_on_grid(grid({{0, 0}, {2, 0}, {4, 0}, {4, 4}, {0, 4}})));  // a straight angle
  EXPECT_FALSE(convex_on_grid(grid({{0, 0}, {4, 0}, {4, 1}, {1, 1}, {1, 4}, {0, 4}})));  // an L
  // A pentagram turns the same way at every vertex but winds twice.
  EXPECT_FALSE(convex_on_grid(grid({{0, 10}, {20, 10}, {4, 0}, {10, 18}, {16, 0}})));
  EXPECT_FALSE(convex_on_grid(grid({{0, 0}, {4, 0}, {8, 0}})));  // no area
}

}  // namespace
}  // namespace cgw
