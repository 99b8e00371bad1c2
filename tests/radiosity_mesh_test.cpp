// Meshing for radiosity: patch and element counts for quadrilaterals, triangles and polygons
// cut into triangles, areas that add up to the polygon's, elements inside their patches, and
// vertices shared within a surface only.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <numbers>

#include "radiosity/mesh.h"
#include "radiosity_test_scenes.h"
#include "scene/scene_loader.h"

namespace cgw {
namespace {

TEST(RadiosityMesh, ARectangleBecomesAGridOfPatchesAndElements) {
  Scene s;
  const int m = test::add_material(s, glm::dvec3(0.5), glm::dvec3(0.0));
  test::add_rectangle(s, {0, 0, 0}, {2, 0, 0}, {0, 1, 0}, m);
  const RadiosityMesh mesh =
      build_radiosity_mesh(s, {.patch_size = 0.5, .element_subdivisions = 3});
  EXPECT_EQ(mesh.patches.size(), 4u * 2u);
  EXPECT_EQ(mesh.quad_patches, 8u);
  EXPECT_EQ(mesh.elements.size(), 8u * 9u);
  EXPECT_EQ(mesh.vertices.size(), (4u * 3u + 1u) * (2u * 3u + 1u)) << "shared by neighbours";
  for (const RadiosityPatch& p : mesh.patches) {
    EXPECT_NEAR(p.area, 0.25, 1e-12);
    EXPECT_EQ(p.elements.size(), 9u);
    double sum = 0.0;
    for (const std::size_t e : p.elements) {
      sum += mesh.elements[e].area;
      // The element's centre lies inside its patch's square.
      EXPECT_LE(std::abs(mesh.elements[e].centre.x - p.centre.x), 0.25);
      EXPECT_LE(std::abs(mesh.elements[e].centre.y - p.centre.y), 0.25);
    }
    EXPECT_NEAR(sum, p.area, 1e-12);
    EXPECT_NEAR(glm::dot(p.normal, glm::dvec3(0, 0, 1)), 1.0, 1e-12);
  }
}

TEST(RadiosityMesh, ATriangleBecomesKSquaredPatchesEachOfESquaredElements) {
  Scene s;
  const int m = test::add_material(s, glm::dvec3(0.5), glm::dvec3(0.0));
  Polygon t;
  t.id = 1;
  t.vertices = {{0, 0, 0}, {1, 0, 0}, {0, 1, 0}};
  t.material = m;
  t.origin = "polygons[0]";
  s.polygons.push_back(t);
  const RadiosityMesh mesh =
      build_radiosity_mesh(s, {.patch_size = 0.5, .element_subdivisions = 2});
  // The longest edge is sqrt(2): k = 3.
  EXPECT_EQ(mesh.triangle_patches, 9u);
  EXPECT_EQ(mesh.elements.size(), 36u);
  for (const RadiosityPatch& p : mesh.patches) {
    EXPECT_EQ(p.elements.size(), 4u);
    EXPECT_NEAR(p.area, 0.5 / 9.0, 1e-12);
  }
}

TEST(RadiosityMesh, AConcavePolygonIsCutIntoTrianglesThatCoverIt) {
  Scene s;
  const int m = test::add_material(s, glm::dvec3(0.5), glm::dvec3(0.0));
  Polygon l;  // an L of area 3
  l.id = 1;
  l.vertices = {{0, 0, 0}, {2, 0, 0}, {2, 1, 0}, {1, 1, 0}, {1, 2, 0}, {0, 2, 0}};
  l.material = m;
  l.origin = "polygons[0]";
  s.polygons.push_back(l);
  const RadiosityMesh mesh = build_radiosity_mesh(s, {.patch_size = 0.3});
  double area = 0.0;
  for (const RadiosityPatch& p : mesh.patches) area += p.area;
  EXPECT_NEAR(area, 3.0, 1e-12);
  EXPECT_EQ(mesh.quad_patches, 0u);
  EXPECT_GT(mesh.triangle_patches, 4u * 4u);
}

TEST(RadiosityMesh, TheCornellBoxMeshesEverySurfaceWithItsReflectanceAndLight) {
  const Scene cornell =
      load_scene(std::filesystem::path(CGW_SOURCE_DIR) / "scenes" / "radiosity_cornell_box.json");
  const RadiosityMesh mesh = build_radiosity_mesh(cornell, {.patch_size = 100.0});
  EXPECT_EQ(mesh.polygons, cornell.polygons.size());
  double light_area = 0.0;
  for (const RadiosityPatch& p : mesh.patches) {
    if (p.emission.x > 0.0) light_area += p.area;
    EXPECT_LT(std::max({p.reflectance.x, p.reflectance.y, p.reflectance.z}), 1.0);
  }
  EXPECT_NEAR(light_area, 130.0 * 105.0, 1e-6) << "the published light: 213-343 x 227-332";
  EXPECT_GT(mesh.patches.size(), 100u);
}

}  // namespace
}  // namespace cgw
