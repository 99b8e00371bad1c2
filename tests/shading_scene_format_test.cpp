// The scene format's shading sections: materials, lights, ambient, analytic surfaces, vertex
// normals from a crease angle, and the errors for bad input (file, place, what is valid).
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <string>

#include "geometry/analytic_surface.h"
#include "scene/scene_loader.h"

namespace cgw {
namespace {

Scene parse(const std::string& text) {
  return parse_scene(text, "shading.json", std::filesystem::temp_directory_path());
}

std::string error_of(const std::string& text) {
  try {
    parse(text);
  } catch (const SceneError& e) {
    return e.what();
  }
  ADD_FAILURE() << "no SceneError for " << text;
  return "";
}

bool contains(const std::string& text, const std::string& part) {
  return text.find(part) != std::string::npos;
}

constexpr const char* kTriangle = R"("vertices": [[0, 0, 0], [1, 0, 0], [0, 1, 0]])";

TEST(ShadingSceneFormat, PolygonsNameMaterialsAndOthersGetTheDefaultFromTheirColour) {
  const Scene s = parse(
      std::string(
          R"({"materials": [{"name": "gold", "diffuse": [0.8, 0.6, 0.2], "specular": [1, 1, 1], "exponent": 50}],
      "polygons": [{)") +
      kTriangle + R"(, "material": "gold"}, {)" + kTriangle + R"(, "color": [0.5, 0.25, 1]}]})");
  ASSERT_EQ(s.polygons.size(), 2u);
  EXPECT_EQ(s.polygons[0].material, 0);
  EXPECT_EQ(s.materials[0].exponent, 50.0);
  EXPECT_EQ(s.materials[0].kd, glm::dvec3(0.8f, 0.6f, 0.2f));
  EXPECT_EQ(s.polygons[1].material, -1);
  const Material d = default_material(s.polygons[1].color);
  EXPECT_EQ(d.kd, glm::dvec3(0.5, 0.25, 1.0));
  EXPECT_EQ(d.ka, d.kd);
  EXPECT_EQ(d.ks, glm::dvec3(0.0));
}

TEST(ShadingSceneFormat, AnUnknownMaterialIsAnErrorAtThePolygonThatNamesIt) {
  const std::string e =
      error_of(std::string(R"({"materials": [{"name": "gold"}], "polygons": [{)") + kTriangle +
               R"(}, {)" + kTriangle + R"(, "material": "glod"}]})");
  EXPECT_TRUE(contains(e, "shading.json: polygons[1]")) << e;
  EXPECT_TRUE(contains(e, "unknown material \"glod\"; defined: gold")) << e;
}

TEST(ShadingSceneFormat, BadMaterialValuesAreErrorsAtTheirKey) {
  EXPECT_TRUE(contains(error_of(R"({"materials": [{"name": "m", "exponent": -1}]})"),
                       "materials[0].exponent: must lie in [0,"));
  EXPECT_TRUE(contains(error_of(R"({"materials": [{"name": "m", "diffuse": [2, 0, 0]}]})"),
                       "materials[0].diffuse"));
  EXPECT_TRUE(contains(error_of(R"({"materials": [{"diffuse": [1, 0, 0]}]})"),
                       "missing required key \"name\""));
  EXPECT_TRUE(contains(error_of(R"({"materials": [{"name": "m"}, {"name": "m"}]})"),
                       "also defined at materials[0]"));
  EXPECT_TRUE(
      contains(error_of(R"({"materials": [{"name": "m", "shininess": 3}]})"), "materials[0]"));
}

TEST(ShadingSceneFormat, ReadsTheThreeKindsOfLightAndTheAmbientIntensity) {
  const Scene s = parse(R"({"ambient": [0.1, 0.2, 0.3], "lights": [
      {"type": "point", "position": [1, 2, 3], "intensity": [2, 2, 2], "attenuation": [1, 0.5, 0.25]},
      {"type": "directional", "direction": [0, -2, 0]},
      {"type": "spot", "position": [0, 5, 0], "direction": [0, -1, 0], "cutoff": 30, "exponent": 8}]})");
  ASSERT_EQ(s.lights.size(), 3u);
  EXPECT_EQ(s.ambient, glm::dvec3(0.1, 0.2, 0.3));
  EXPECT_EQ(s.lights[0].c1, 0.5);
  EXPECT_EQ(s.lights[0].intensity, glm::dvec3(2.0));
  EXPECT_EQ(s.lights[1].kind, LightKind::directional);
  EXPECT_EQ(s.lights[1].direction, glm::dvec3(0, -1, 0));  // normalised
  EXPECT_EQ(s.lights[2].spot_cutoff_deg, 30.0);
}

TEST(ShadingSceneFormat, LightsThatCannotBeAreErrorsThatSayWhy) {
  EXPECT_TRUE(contains(error_of(R"({"lights": [{"type": "area", "position": [0, 0, 0]}]})"),
                       "unknown light type \"area\"; valid: point, directional, spot"));
  EXPECT_TRUE(contains(
      error_of(
          R"({"lights": [{"type": "directional", "position": [0, 0, 0], "direction": [0, 0, 1]}]})"),
      "a directional light has no position"));
  EXPECT_TRUE(contains(error_of(R"({"lights": [{"type": "spot", "position": [0, 0, 0]}]})"),
                       "needs \"direction\""));
  EXPECT_TRUE(
      contains(error_of(R"({"lights": [{"position": [0, 0, 0], "attenuation": [0, 0, 0]}]})"),
               "must not all be 0"));
  EXPECT_TRUE(
      contains(error_of(R"({"lights": [{"position": [0, 0, 0], "intensity": [-1, 0, 0]}]})"),
               "lights[0].intensity"));
  EXPECT_TRUE(contains(error_of(R"({"lights": [{"type": "directional", "direction": [0, 0, 0]}]})"),
                       "non-zero length"));
  EXPECT_TRUE(contains(error_of(R"({"lights": [{"position": [0, 0, 0], "cutoff": 10}]})"),
                       "only a spot light has a cone"));
  EXPECT_TRUE(
      contains(error_of(R"({"lights": [{"position": [0, 0, "x"]}]})"), "lights[0].position"));
}

TEST(ShadingSceneFormat, AZeroNormalIsAnErrorAtItsPolygon) {
  const std::string e = error_of(std::string(R"({"polygons": [{)") + kTriangle +
                                 R"(, "normals": [[0, 0, 1], [0, 0, 0], [0, 0, 1]]}]})");
  EXPECT_TRUE(contains(e, "polygons[0]: normal 1")) << e;
}

TEST(ShadingSceneFormat, SurfacesAreTessellatedOnTheirExactSurfaceWithExactNormals) {
  const Scene s = parse(R"({"surfaces": [
      {"type": "sphere", "center": [1, 2, 3], "radius": 2, "slices": 16, "stacks": 8},
      {"type": "cylinder", "radius": 0.5, "height": 3, "slices": 12, "stacks": 2},
      {"type": "torus", "radius": 0.25, "major_radius": 1, "slices": 10, "stacks": 6}]})");
  ASSERT_EQ(s.surfaces.size(), 3u);
  // Sphere: two triangles per cell, one at each pole cell; cylinder and torus: two per cell.
  EXPECT_EQ(s.polygons.size(), std::size_t(16 * (2 * 8 - 2) + 12 * 2 * 2 + 10 * 6 * 2));
  for (const Polygon& p : s.polygons) {
    const AnalyticSurface& a = s.surfaces[std::size_t(p.surface)];
    ASSERT_EQ(p.normals.size(), 3u);
    for (std::size_t i = 0; i < 3; ++i) {
      EXPECT_NEAR(implicit_value(a, p.vertices[i]), 0.0, 1e-12) << p.origin;
      EXPECT_NEAR(glm::length(p.normals[i] - surface_normal(a, p.vertices[i])), 0.0, 1e-12)
          << p.origin;
    }
    // Outward: the winding's normal agrees with the surface's.
    const glm::dvec3 face =
        glm::cross(p.vertices[1] - p.vertices[0], p.vertices[2] - p.vertices[0]);
    EXPECT_GT(glm::dot(face, p.normals[0] + p.normals[1] + p.normals[2]), 0.0) << p.origin;
  }
  EXPECT_NE(s.polygons.front().object, s.polygons.back().object);  // one object per surface
}

TEST(ShadingSceneFormat, BadSurfacesAreErrorsAtTheirKey) {
  EXPECT_TRUE(contains(error_of(R"({"surfaces": [{"type": "cone"}]})"),
                       "unknown surface type \"cone\"; valid: sphere, cylinder, torus"));
  EXPECT_TRUE(contains(error_of(R"({"surfaces": [{"type": "sphere", "radius": 0}]})"),
                       "surfaces[0].radius: must be positive"));
  EXPECT_TRUE(contains(error_of(R"({"surfaces": [{"type": "sphere", "slices": 2}]})"),
                       "surfaces[0].slices: must be a whole number in [3, 4096]"));
  EXPECT_TRUE(
      contains(error_of(R"({"surfaces": [{"type": "torus", "radius": 1, "major_radius": 0.5}]})"),
               "major_radius > radius"));
  EXPECT_TRUE(contains(error_of(R"({"surfaces": [{"type": "sphere", "height": 1}]})"),
                       "only a cylinder has a height"));
  EXPECT_TRUE(contains(error_of(R"({"surfaces": [{"type": "sphere", "material": "none"}]})"),
                       "unknown material \"none\""));
}

TEST(ShadingSceneFormat, TheCreaseAngleSmoothsWithinItAndSplitsAcrossIt) {
  // Two faces meeting at 90 degrees along the edge x = 0.
  const std::string mesh =
      R"({"meshes": [{"vertices": [[-1, 0, 0], [0, 0, 0], [0, 1, 0], [-1, 1, 0], [0, 0, -1], [0, 1, -1]],
      "faces": [[0, 1, 2, 3], [1, 4, 5, 2]], "crease_angle": )";
  const Scene smooth = parse(mesh + "100}]}");
  const Scene split = parse(mesh + "80}]}");
  const glm::dvec3 averaged = glm::normalize(glm::dvec3(1, 0, 1));
  EXPECT_NEAR(glm::length(smooth.polygons[0].normals[1] - averaged), 0.0, 1e-12);
  EXPECT_NEAR(glm::length(smooth.polygons[1].normals[0] - averaged), 0.0, 1e-12);
  EXPECT_EQ(split.polygons[0].normals[1], glm::dvec3(0, 0, 1));
  EXPECT_EQ(split.polygons[1].normals[0], glm::dvec3(1, 0, 0));
  EXPECT_EQ(smooth.polygons[0].normals[0], glm::dvec3(0, 0, 1));  // a corner on one face only
  EXPECT_TRUE(
      contains(error_of(mesh + "200}]}"), "meshes[0].crease_angle: must be an angle in [0, 180]"));
}

TEST(ShadingSceneFormat, NewtonFindsTheExactHitOfARayOnEachSurface) {
  AnalyticSurface torus;
  torus.kind = SurfaceKind::torus;
  torus.radius = 0.5;
  torus.major_radius = 2.0;
  // Straight down onto the top of the tube at x = 2: the hit is at y = 0.5.
  const auto t = exact_hit(torus, {2, 5, 0}, {0, -1, 0}, 4.45, 1.0);
  ASSERT_TRUE(t.has_value());
  EXPECT_NEAR(*t, 4.5, 1e-12);
  AnalyticSurface sphere;
  const auto s = exact_hit(sphere, {0, 0, 5}, {0, 0, -1}, 4.05, 1.0);
  ASSERT_TRUE(s.has_value());
  EXPECT_NEAR(*s, 4.0, 1e-12);
  EXPECT_FALSE(
      exact_hit(sphere, {2, 0, 5}, {0, 0, -1}, 5.0, 0.5).has_value());  // passes the sphere by
}

}  // namespace
}  // namespace cgw
