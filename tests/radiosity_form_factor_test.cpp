// The form-factor family against the closed forms: the tabulated values of the catalogue, the
// closed cube's rows summing to 1, reciprocity, the hemicube's delta form factors tending to 1
// and its error at resolution 128, ray casting to its sampling error, every visibility algorithm
// drawing the same hemicube, and the errors for input no method can use.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <numbers>

#include "radiosity/closed_forms.h"
#include "radiosity/form_factor/form_factor_method.h"
#include "radiosity/form_factor/hemicube.h"
#include "radiosity/radiosity.h"
#include "radiosity_test_scenes.h"
#include "visibility/registry.h"

namespace cgw {
namespace {

FormFactorMatrix form_factors(const Scene& scene, const std::string& method,
                              const MeshOptions& mesh_options = {}) {
  const RadiosityMesh mesh = build_radiosity_mesh(scene, mesh_options);
  return compute_form_factors(mesh, parse_choice(FormFactorRegistry::instance(), method), 2);
}

// The patch-to-patch factor of the whole of polygon a to the whole of polygon b: the area
// weighted mean of a's elements' factors to b's patches.
double polygon_factor(const Scene& scene, const std::string& method, PolygonId a, PolygonId b,
                      const MeshOptions& mesh_options = {}) {
  const RadiosityMesh mesh = build_radiosity_mesh(scene, mesh_options);
  const FormFactorMatrix f =
      compute_form_factors(mesh, parse_choice(FormFactorRegistry::instance(), method), 2);
  double sum = 0.0, area = 0.0;
  for (std::size_t e = 0; e < mesh.elements.size(); ++e) {
    if (mesh.patch_of(e).polygon != a) continue;
    area += mesh.elements[e].area;
    for (std::size_t j = 0; j < mesh.patches.size(); ++j) {
      if (mesh.patches[j].polygon == b) sum += mesh.elements[e].area * f.at(e, j);
    }
  }
  return sum / area;
}

TEST(RadiosityClosedForms, GiveTheCataloguesValuesForUnitSquares) {
  EXPECT_NEAR(parallel_rectangles_form_factor(1, 1, 1), 0.199825, 1e-6);
  EXPECT_NEAR(perpendicular_rectangles_form_factor(1, 1, 1), 0.200044, 1e-6);
  EXPECT_NEAR(point_to_disk_form_factor(1, 1), 0.5, 1e-15);
  // A differential area under the corner of an infinite plane's quarter sees a quarter of it.
  EXPECT_NEAR(point_to_corner_rectangle_form_factor(1e9, 1e9, 1), 0.25, 1e-8);
}

TEST(RadiosityClosedForms, ObeyReciprocityForUnequalRectanglesAtARightAngle) {
  // A_1 F_12 = A_2 F_21: rectangle 1 is 2 x 1 (w = 1 off the shared edge l = 2), rectangle 2 is
  // 2 x 3; the formula is not symmetric in w and h, so this checks it.
  const double l = 2, w = 1, h = 3;
  EXPECT_NEAR(l * w * perpendicular_rectangles_form_factor(l, w, h),
              l * h * perpendicular_rectangles_form_factor(l, h, w), 1e-12);
}

TEST(RadiosityAnalytic, ParallelUnitSquaresAtDistanceOneGive0_199825) {
  EXPECT_NEAR(polygon_factor(test::parallel_squares(1.0), "analytic", 1, 2), 0.199825, 1e-6);
}

TEST(RadiosityAnalytic, PerpendicularUnitSquaresSharingAnEdgeGive0_200044) {
  EXPECT_NEAR(polygon_factor(test::perpendicular_squares(), "analytic", 1, 2), 0.200044, 1e-6);
}

TEST(RadiosityAnalytic, EveryRowOfAClosedBoxSumsToOneAndReciprocityHolds) {
  const Scene box = test::uniform_box({1.0, 2.0, 3.0}, glm::dvec3(0.5), glm::dvec3(0.0));
  const RadiosityMesh mesh = build_radiosity_mesh(box, {});
  const FormFactorMatrix f = compute_form_factors(mesh, {"analytic", {}, "analytic"});
  ASSERT_EQ(f.patches, 6u);
  for (std::size_t i = 0; i < 6; ++i) {
    EXPECT_NEAR(f.row_sum(i), 1.0, 1e-12) << "face " << i;
    EXPECT_EQ(f.at(i, i), 0.0);
    for (std::size_t j = 0; j < 6; ++j) {
      EXPECT_NEAR(mesh.patches[i].area * f.at(i, j), mesh.patches[j].area * f.at(j, i), 1e-12)
          << i << " " << j;
    }
  }
}

TEST(RadiosityAnalytic, TheSixFacesOfACubeSeenFromOneSumToOne) {
  const FormFactorMatrix f = form_factors(
      test::uniform_box(glm::dvec3(1.0), glm::dvec3(0.5), glm::dvec3(0.0)), "analytic");
  EXPECT_NEAR(f.at(0, 1), 0.199825, 1e-6) << "the opposite face";
  for (std::size_t j = 2; j < 6; ++j) EXPECT_NEAR(f.at(0, j), 0.200044, 1e-6) << "side " << j;
  EXPECT_NEAR(f.row_sum(0), 1.0, 1e-12);
}

TEST(RadiosityAnalytic, RefusesPairsWithoutAClosedFormAndSaysWhatToUse) {
  try {
    form_factors(test::uniform_box(glm::dvec3(1.0), glm::dvec3(0.5), glm::dvec3(0.0)), "analytic",
                 {.patch_size = 0.5});
    FAIL() << "subdivided faces have no closed form here";
  } catch (const UsageError& e) {
    EXPECT_NE(std::string(e.what()).find("use hemicube or ray-cast"), std::string::npos)
        << e.what();
  }
}

TEST(RadiosityHemicube, DeltaFormFactorsSumTowardsOneAsTheResolutionGrows) {
  double previous_error = 1.0;
  for (const int r : {8, 32, 128, 256}) {
    const double sum = hemicube_weights(r).sum();
    const double error = std::abs(sum - 1.0);
    std::printf("hemicube resolution %4d: sum of delta form factors %.9f, |1 - sum| %.3e\n", r, sum,
                error);
    EXPECT_LT(error, previous_error) << r;
    previous_error = error;
  }
  EXPECT_LT(previous_error, 1e-4) << "at 256";
}

TEST(RadiosityHemicube, DeltaFormFactorsAreTheProjectedSolidAngle) {
  // The top face's centre pixel of side s at distance 1: solid angle s^2, cos = 1, over pi.
  EXPECT_DOUBLE_EQ(hemicube_top_delta(0, 0, 0.01), 0.01 / std::numbers::pi);
  // A side pixel at height z: distance sqrt(1 + z^2), cos(theta) on the face 1/r, cos to the
  // normal z/r: dA z / (pi r^4).
  const double z = 0.5, r2 = 1.0 + z * z;
  EXPECT_DOUBLE_EQ(hemicube_side_delta(0, z, 0.01), 0.01 * z / (std::numbers::pi * r2 * r2));
}

TEST(RadiosityHemicube, PointToSquareIsWithinATenthOfAPercentAtResolution128) {
  // One patch per square: the hemicube stands at the centre of the lower square, so its value is
  // the point-to-area factor of the centre: four corner rectangles of 0.5 x 0.5 at height 1.
  const double exact = 4.0 * point_to_corner_rectangle_form_factor(0.5, 0.5, 1.0);
  const double hemicube =
      polygon_factor(test::parallel_squares(1.0), "hemicube:resolution=128", 1, 2);
  std::printf("point to square: hemicube 128 %.7f, closed form %.7f, error %.3e\n", hemicube, exact,
              std::abs(hemicube - exact) / exact);
  EXPECT_LT(std::abs(hemicube - exact) / exact, 1e-3);
}

TEST(RadiosityHemicube, AreaToAreaOfElementsApproachesTheClosedForm) {
  // 16 x 16 elements on the lower square, each with its own hemicube: their mean is the
  // area-to-area factor within the midpoint rule's error.
  const double f = polygon_factor(test::parallel_squares(1.0), "hemicube:resolution=128", 1, 2,
                                  {.patch_size = 0.0, .element_subdivisions = 16});
  std::printf("area to area: hemicube 128 over 16 x 16 elements %.7f, closed form 0.199825\n", f);
  EXPECT_NEAR(f, 0.199825, 0.199825 * 2e-3);
}

TEST(RadiosityHemicube, PointToDiskIsWithinAPercentOfTheClosedForm) {
  // A 256-sided polygon of radius 1 at height 1 over a unit square's centre.
  Scene s = test::parallel_squares(1.0);
  s.polygons.pop_back();
  Polygon disk;
  disk.id = 2;
  disk.material = 0;
  disk.origin = "disk";
  const int sides = 256;
  for (int k = 0; k < sides; ++k) {
    const double a = 2.0 * std::numbers::pi * k / sides;  // as the square above: facing down
    disk.vertices.push_back({0.5 + std::cos(a), 1.0, 0.5 + std::sin(a)});
  }
  s.polygons.push_back(disk);
  const double hemicube = polygon_factor(s, "hemicube:resolution=128", 1, 2);
  const double exact = point_to_disk_form_factor(1.0, 1.0);
  std::printf("point to disk: hemicube 128 %.6f, closed form %.6f\n", hemicube, exact);
  EXPECT_NEAR(hemicube, exact, 0.01 * exact);
}

TEST(RadiosityHemicube, RowsOfAClosedBoxSumToOneWithinTheDeltaSum) {
  const FormFactorMatrix f =
      form_factors(test::uniform_box({1.0, 2.0, 3.0}, glm::dvec3(0.5), glm::dvec3(0.0)),
                   "hemicube:resolution=64", {.patch_size = 0.5});
  const double delta_error = std::abs(hemicube_weights(64).sum() - 1.0);
  for (std::size_t e = 0; e < f.elements; ++e) {
    EXPECT_NEAR(f.row_sum(e), 1.0, delta_error + 1e-12) << "element " << e;
  }
}

TEST(RadiosityHemicube, FromAFaceCentreOfACubeGivesThePointToAreaFactors) {
  // One hemicube at the floor's centre: the ceiling in closed form (four corner rectangles), each
  // wall a quarter of the rest by symmetry; the walls' shared edges run through pixel centres on
  // the top face's diagonals, and the tie rule gives those pixels to one wall: the aliasing.
  const Scene box = test::uniform_box(glm::dvec3(1.0), glm::dvec3(0.5), glm::dvec3(0.0));
  const FormFactorMatrix h = form_factors(box, "hemicube:resolution=128");
  const double ceiling = 4.0 * point_to_corner_rectangle_form_factor(0.5, 0.5, 1.0);
  EXPECT_NEAR(h.at(0, 1), ceiling, 1e-4 * ceiling);
  for (std::size_t j = 2; j < 6; ++j) {
    std::printf("hemicube 128, floor centre to wall %zu: %.6f (closed form %.6f)\n", j, h.at(0, j),
                (1.0 - ceiling) / 4.0);
    EXPECT_NEAR(h.at(0, j), (1.0 - ceiling) / 4.0, 0.01 * (1.0 - ceiling) / 4.0) << j;
  }
}

TEST(RadiosityHemicube, ElementsOfACubeMatchTheAnalyticFactorsAndReciprocity) {
  // 8 x 8 elements per face, each with its own hemicube: the faces' rows are area-to-area.
  const Scene box = test::uniform_box(glm::dvec3(1.0), glm::dvec3(0.5), glm::dvec3(0.0));
  const FormFactorMatrix exact = form_factors(box, "analytic");
  const RadiosityMesh mesh = build_radiosity_mesh(box, {.element_subdivisions = 8});
  const RadiositySystem h = patch_system(
      mesh, compute_form_factors(mesh, {"hemicube", {{"resolution", "64"}}, "hemicube"}, 2));
  for (std::size_t i = 0; i < 6; ++i) {
    for (std::size_t j = 0; j < 6; ++j) {
      EXPECT_NEAR(h.form_factor(i, j), exact.at(i, j), 2e-3) << i << " " << j;
      EXPECT_NEAR(h.form_factor(i, j), h.form_factor(j, i), 2e-3) << "equal faces: F_ij = F_ji";
    }
  }
}

TEST(RadiosityHemicube, EveryVisibilityAlgorithmDrawsTheSameFaces) {
  const Scene box = test::uniform_box({1.0, 2.0, 3.0}, glm::dvec3(0.5), glm::dvec3(0.0));
  const FormFactorMatrix zbuffer = form_factors(box, "hemicube:resolution=32", {.patch_size = 1.0});
  std::size_t checked = 0;
  for (const VisibilityAlgorithmInfo& info : VisibilityRegistry::instance().all()) {
    if (info.independent_peer) continue;
    const FormFactorMatrix f =
        form_factors(box, "hemicube:resolution=32:visibility=" + info.name, {.patch_size = 1.0});
    for (std::size_t k = 0; k < f.values.size(); ++k) {
      ASSERT_NEAR(f.values[k], zbuffer.values[k], 1e-3) << info.name << " at " << k;
    }
    ++checked;
  }
  EXPECT_GE(checked, 5u);
}

TEST(RadiosityHemicube, EveryDepthFormatOfTheZBufferDrawsTheSameFacesWithinItsPrecision) {
  const Scene box = test::uniform_box({1.0, 2.0, 3.0}, glm::dvec3(0.5), glm::dvec3(0.0));
  const FormFactorMatrix reference =
      form_factors(box, "hemicube:resolution=32:visibility=raycast", {.patch_size = 1.0});
  const VisibilityAlgorithmInfo& zbuffer = VisibilityRegistry::instance().get("zbuffer");
  const auto format = std::find_if(zbuffer.options.begin(), zbuffer.options.end(),
                                   [](const OptionSpec& o) { return o.name == "depth-format"; });
  ASSERT_NE(format, zbuffer.options.end());
  for (const std::string& choice : format->choices) {
    const FormFactorMatrix f =
        form_factors(box, "hemicube:resolution=32:depth-format=" + choice, {.patch_size = 1.0});
    for (std::size_t k = 0; k < f.values.size(); ++k)
      ASSERT_NEAR(f.values[k], reference.values[k], 1e-3) << choice << " at " << k;
  }
}

TEST(RadiosityFormFactors, RowsAreTheSameOnOneThreadAndOnTwo) {
  const Scene box = test::uniform_box({1.0, 2.0, 3.0}, glm::dvec3(0.5), glm::dvec3(0.0));
  const RadiosityMesh mesh = build_radiosity_mesh(box, {.patch_size = 1.0});
  for (const FormFactorInfo& info : FormFactorRegistry::instance().all()) {
    if (info.is_reference) continue;
    const Choice choice{info.name, {}, info.name};
    EXPECT_EQ(compute_form_factors(mesh, choice, 1).values,
              compute_form_factors(mesh, choice, 2).values)
        << info.name;
  }
}

TEST(RadiosityRayCast, EveryCasterGivesTheSameRows) {
  Scene s = test::parallel_squares(1.0);
  test::add_rectangle(s, {0.25, 0.5, 0.25}, {0.5, 0, 0}, {0, 0, 0.5}, 0);
  const FormFactorMatrix fast = form_factors(s, "ray-cast:samples=64", {.patch_size = 0.5});
  for (const char* caster : {"brute-force", "kdtree"}) {
    EXPECT_EQ(
        form_factors(s, std::string("ray-cast:samples=64:caster=") + caster, {.patch_size = 0.5})
            .values,
        fast.values)
        << caster;
  }
}

TEST(RadiosityHemicube, UnfoldsIntoACrossWhoseArmsShowTheWallsAroundTheTop) {
  // The floor's hemicube in a closed unit cube: the ceiling in the middle, along +u (the floor's
  // first edge, towards z = 1) the wall z = 1 above it, nothing missing but the corners.
  const Scene box = test::uniform_box(glm::dvec3(1.0), glm::dvec3(0.5), glm::dvec3(0.0));
  const RadiosityMesh mesh = build_radiosity_mesh(box, {});
  const int r = 32;
  const HemicubeFaces faces = draw_hemicube(mesh, 0, {{"resolution", std::to_string(r)}});
  const std::vector<std::size_t> canvas = unfold_hemicube(faces);
  ASSERT_EQ(canvas.size(), std::size_t(4 * r * r));
  const std::size_t per_face = std::size_t(r) * std::size_t(r);
  const auto seen = [&](int col, int row) {
    const std::size_t k = canvas[std::size_t(row) * std::size_t(2 * r) + std::size_t(col)];
    return k == kNotOnTheHemicube ? PolygonId(999) : faces.faces[k / per_face].ids[k % per_face];
  };
  EXPECT_EQ(seen(r, r), 2u) << "the ceiling";
  EXPECT_EQ(seen(r, r / 4), 6u) << "above the top: the wall z = 1";
  EXPECT_EQ(seen(r, 2 * r - r / 4), 5u) << "below: the wall z = 0";
  EXPECT_EQ(seen(2 * r - r / 4, r), 4u) << "right (+v = +x): the wall x = 1";
  EXPECT_EQ(seen(r / 4, r), 3u) << "left: the wall x = 0";
  EXPECT_EQ(seen(0, 0), 999u) << "a corner";
  std::size_t covered = 0;
  for (int row = 0; row < 2 * r; ++row) {
    for (int col = 0; col < 2 * r; ++col) {
      const PolygonId id = seen(col, row);
      EXPECT_NE(id, kBackgroundId) << col << "," << row;
      covered += id != 999u;
    }
  }
  EXPECT_EQ(covered, std::size_t(3 * r * r)) << "the top face and four half faces";
}

TEST(RadiosityHemicube, BadResolutionOrVisibilityIsAUsageErrorNamingIt) {
  const Scene s = test::parallel_squares(1.0);
  for (const char* bad :
       {"hemicube:resolution=0", "hemicube:resolution=-3", "hemicube:visibility=nonsense",
        "hemicube:depth-format=fixed16:visibility=raycast"}) {
    EXPECT_THROW(form_factors(s, bad), UsageError) << bad;
  }
  try {
    form_factors(s, "hemicube:resolution=0");
  } catch (const UsageError& e) {
    EXPECT_NE(std::string(e.what()).find("resolution"), std::string::npos) << e.what();
  }
}

TEST(RadiosityRayCast, ParallelSquaresConvergeToTheClosedForm) {
  for (const int n : {256, 4096, 16384}) {
    const double f =
        polygon_factor(test::parallel_squares(1.0), "ray-cast:samples=" + std::to_string(n), 1, 2);
    std::printf("ray-cast contour %5d: parallel squares %.6f (0.199825)\n", n, f);
    EXPECT_NEAR(f, 0.199825, (n >= 16384 ? 0.005 : 0.03) * 0.199825) << n;
  }
}

TEST(RadiosityRayCast, TheContourKernelConvergesWhereThePointKernelDoesNotAtASharedEdge) {
  // Along a shared edge the point-pair kernel is unbounded (infinite variance); the exact
  // point-to-patch factor is bounded, so only the points on the element are sampled. The four
  // walls seen from a cube's floor are four estimates of one number, 0.200044.
  const Scene cube = test::uniform_box(glm::dvec3(1.0), glm::dvec3(0.5), glm::dvec3(0.0));
  const auto worst_wall = [&](const std::string& method) {
    const FormFactorMatrix f = form_factors(cube, method);
    double worst = 0.0;
    for (std::size_t j = 2; j < 6; ++j)
      worst = std::max(worst, std::abs(f.at(0, j) - 0.200044) / 0.200044);
    std::printf("%s: the worst of four walls is off by %.4f\n", method.c_str(), worst);
    return worst;
  };
  for (const char* samples : {"4096", "65536"}) {
    const double contour = worst_wall(std::string("ray-cast:samples=") + samples);
    EXPECT_LT(contour, 0.03) << samples;
    EXPECT_GT(worst_wall(std::string("ray-cast:kernel=point:samples=") + samples), 2.0 * contour)
        << samples;
  }
  EXPECT_LT(worst_wall("ray-cast:samples=65536"), 0.01);
}

TEST(RadiosityNusselt, EveryRayOfAClosedBoxLandsSoEachRowSumsToOne) {
  const FormFactorMatrix f =
      form_factors(test::uniform_box({1.0, 2.0, 3.0}, glm::dvec3(0.5), glm::dvec3(0.0)),
                   "nusselt:samples=256", {.patch_size = 1.0});
  for (std::size_t e = 0; e < f.elements; ++e) EXPECT_NEAR(f.row_sum(e), 1.0, 1e-12) << e;
}

TEST(RadiosityNusselt, ConvergesToThePointToAreaFactorWithinItsStandardError) {
  // From the floor's centre of a unit cube the ceiling covers 0.2394565 of the disk; a binomial
  // fraction of 65536 stratified rays has a standard error under 0.0017.
  const FormFactorMatrix f =
      form_factors(test::uniform_box(glm::dvec3(1.0), glm::dvec3(0.5), glm::dvec3(0.0)),
                   "nusselt:samples=65536");
  const double exact = 4.0 * point_to_corner_rectangle_form_factor(0.5, 0.5, 1.0);
  std::printf("nusselt 65536: floor centre to ceiling %.6f (closed form %.6f)\n", f.at(0, 1),
              exact);
  EXPECT_NEAR(f.at(0, 1), exact, 0.005);
}

TEST(RadiosityFormFactors, EveryMethodKeepsTheRowsOfAClosedBoxNearOne) {
  const Scene box = test::uniform_box({1.0, 2.0, 3.0}, glm::dvec3(0.5), glm::dvec3(0.0));
  for (const FormFactorInfo& info : FormFactorRegistry::instance().all()) {
    const MeshOptions mesh{.patch_size = info.is_reference ? 0.0 : 1.0};
    const FormFactorMatrix f = form_factors(box, info.name, mesh);
    double worst = 0.0;
    for (std::size_t e = 0; e < f.elements; ++e)
      worst = std::max(worst, std::abs(f.row_sum(e) - 1.0));
    std::printf("%s with its defaults: rows of a closed box sum to 1 within %.2e\n",
                info.name.c_str(), worst);
    EXPECT_LT(worst, 0.1) << info.name;
  }
}

TEST(RadiosityRayCast, TheContourKernelsRowsOfAnUnoccludedClosedBoxSumToOne) {
  // The same points on an element for every patch: at each of them the exact point-to-patch
  // factors add up to 1, and every shadow ray arrives.
  const FormFactorMatrix f =
      form_factors(test::uniform_box({1.0, 2.0, 3.0}, glm::dvec3(0.5), glm::dvec3(0.0)),
                   "ray-cast:samples=16", {.patch_size = 1.0});
  for (std::size_t e = 0; e < f.elements; ++e) EXPECT_NEAR(f.row_sum(e), 1.0, 1e-12) << e;
}

TEST(RadiosityRayCast, ABlockerBetweenTheSquaresCastsItsShadow) {
  Scene s = test::parallel_squares(1.0);
  // A square at half height covering the middle quarter of the view, facing down.
  test::add_rectangle(s, {0.25, 0.5, 0.25}, {0.5, 0, 0}, {0, 0, 0.5}, 0);
  const double open = polygon_factor(test::parallel_squares(1.0), "ray-cast:samples=256", 1, 2);
  const double blocked = polygon_factor(s, "ray-cast:samples=256", 1, 2);
  EXPECT_LT(blocked, 0.8 * open);
  const double hemicube = polygon_factor(s, "hemicube:resolution=128", 1, 2);
  const double hemicube_open =
      polygon_factor(test::parallel_squares(1.0), "hemicube:resolution=128", 1, 2);
  EXPECT_LT(hemicube, 0.8 * hemicube_open);
}

}  // namespace
}  // namespace cgw
