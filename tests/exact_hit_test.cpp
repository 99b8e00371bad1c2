// The exact judge of disputed pixels (measure/exact_hit.h): away from edges it names what the
// reference names (two independent implementations: snapped coverage with double depths
// against binary128 determinants on the unsnapped triangles); on an edge or a depth tie it
// declines to call.
#include "measure/exact_hit.h"

#include <gtest/gtest.h>

#include "measure/triangle_soup.h"
#include "measure/visibility_experiment.h"

namespace cgw {
namespace {

TEST(ExactHit, AwayFromEdgesItNamesTheReferencesPolygon) {
  const Scene soup = make_triangle_soup(
      {.triangles = 400, .width = 64, .height = 48, .depth_complexity = 6, .seed = 5});
  const ScreenScene screen = build_screen_scene(soup);
  const VisibilityRun reference =
      run_visibility(VisibilityRegistry::instance().get("raycast"), {}, screen);
  std::vector<PixelAnswers> pixels;
  for (int j = 0; j < screen.height(); ++j) {
    for (int i = 0; i < screen.width(); ++i) {
      pixels.push_back({i, j, reference.frame.ids[reference.frame.index(i, j)], kBackgroundId});
    }
  }
  const std::vector<Judgement> judged = judge_pixels(screen, pixels);
  int agreed = 0, near_edges = 0;
  for (std::size_t k = 0; k < pixels.size(); ++k) {
    // Snapping moves an edge by at most half a grid step in x and y.
    if (judged[k].edge_distance < 1.5 / kSubpixelSteps) {
      ++near_edges;
      continue;
    }
    if (pixels[k].first == kBackgroundId) continue;  // nearest edge of no polygon: not checked
    EXPECT_EQ(judged[k].verdict, ExactVerdict::first_right)
        << "pixel " << pixels[k].i << "," << pixels[k].j;
    ++agreed;
  }
  EXPECT_GT(agreed, 1000);
  EXPECT_LT(near_edges, 30);
}

TEST(ExactHit, DeclinesToCallARayThroughAnEdgeOrAtADepthTie) {
  // Two triangles sharing the diagonal x = y of the image plane at depth 5: the pixel centres
  // on the diagonal lie on the shared edge.
  Scene s = make_triangle_soup({.triangles = 1, .width = 16, .height = 16, .seed = 1});
  const double d = 5.0, h = std::tan(s.camera.fovy_deg * 3.14159265358979323846 / 360.0) * d;
  s.polygons.clear();
  Polygon a, b;
  a.id = 1, b.id = 2;
  a.vertices = {{-h, h, -d}, {h, h, -d}, {h, -h, -d}};
  b.vertices = {{-h, h, -d}, {h, -h, -d}, {-h, -h, -d}};
  s.polygons = {a, b};
  const ScreenScene screen = build_screen_scene(s);
  const std::vector<PixelAnswers> on_edge{{7, 7, 1, 2}, {3, 3, 1, 2}};
  for (const Judgement& g : judge_pixels(screen, on_edge))
    EXPECT_EQ(g.verdict, ExactVerdict::too_close);
  const std::vector<PixelAnswers> off_edge{{9, 3, 1, 2}, {3, 9, 1, 2}};
  const std::vector<Judgement> off = judge_pixels(screen, off_edge);
  EXPECT_EQ(off[0].verdict, ExactVerdict::first_right);   // above the diagonal: triangle 1
  EXPECT_EQ(off[1].verdict, ExactVerdict::second_right);  // below it: triangle 2
  // The same triangle twice: equal depths everywhere.
  s.polygons = {a, a};
  s.polygons[1].id = 2;
  const ScreenScene twice = build_screen_scene(s);
  const std::vector<PixelAnswers> tie{{9, 3, 1, 2}};
  EXPECT_EQ(judge_pixels(twice, tie)[0].verdict, ExactVerdict::too_close);
}

}  // namespace
}  // namespace cgw
