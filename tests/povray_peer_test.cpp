// POV-Ray 3.7 as the ray tracer's peer (workbench/peers/povray_scene.h, `workbench povray`): the
// scene we write says what we trace, and POV-Ray's image of it agrees with ours.
#include "peers/povray_peer.h"

#include <gtest/gtest.h>

#include <filesystem>

#include "peers/povray_scene.h"
#include "raytrace/raytrace_method.h"
#include "scene/scene_loader.h"
#include "workbench_runner.h"

namespace cgw {
namespace {

const std::filesystem::path kScenes = std::filesystem::path(CGW_SOURCE_DIR) / "scenes";

std::size_t count(const std::string& text, const std::string& word) {
  std::size_t n = 0;
  for (std::size_t at = text.find(word); at != std::string::npos; at = text.find(word, at + 1)) ++n;
  return n;
}

TEST(PovrayScene, SaysTheSameLimitsGeometryAndMaterials) {
  const Scene scene = load_scene(kScenes / "raytrace_glass_sphere.json");
  const RaytraceSettings s =
      raytrace_settings("whitted", {{"max-depth", "7"}, {"min-weight", "0.01"}});
  const peers::PovScene pov = peers::pov_scene(scene, "blinn", s);
  // POV-Ray counts the primary ray as a level.
  EXPECT_NE(pov.text.find("max_trace_level 8\n"), std::string::npos);
  EXPECT_NE(pov.text.find("adc_bailout 0.01\n"), std::string::npos);
  // Every polygon as its triangles: 64 tiles of two, and the two spheres' faces.
  std::size_t triangles = 0;
  for (const Polygon& p : scene.polygons) triangles += p.vertices.size() - 2;
  EXPECT_EQ(pov.triangles, triangles);
  EXPECT_EQ(count(pov.text, "triangle {"), triangles);
  // Left-handed: the eye at z = 5.5 is written at -5.5.
  EXPECT_NE(pov.text.find("location <0, 1.2, -5.5>"), std::string::npos);
  // The glass: transmit 0.9, ior 1.5, mirror 0.1, a Blinn highlight of exponent 120.
  EXPECT_NE(pov.text.find("interior { ior 1.5 }"), std::string::npos);
  EXPECT_NE(pov.text.find("reflection { rgb <0.100000001, 0.100000001, 0.100000001> }"),
            std::string::npos);  // the scene reader keeps colours in float
  EXPECT_NE(pov.text.find("roughness 0.00833333333"), std::string::npos);
  EXPECT_NE(pov.text.find(", 0.9> }"), std::string::npos);
  EXPECT_EQ(count(pov.text, "light_source"), 1u);
  // shadows=rays blocks light at the glass; POV-Ray does not, and says so.
  ASSERT_EQ(pov.approximations.size(), 1u);
  EXPECT_NE(pov.approximations[0].find("shadows"), std::string::npos);
  RaytraceSettings filtered = s;
  filtered.shadows = RayShadows::filtered;
  EXPECT_TRUE(peers::pov_scene(scene, "blinn", filtered).approximations.empty());
}

TEST(PovrayScene, NamesWhatItCannotSayTheSameWay) {
  // A spot light, distance attenuation and a coloured highlight.
  const Scene scene = load_scene(kScenes / "shading_spheres.json");
  RaytraceSettings s;
  s.shadows = RayShadows::filtered;
  const peers::PovScene pov = peers::pov_scene(scene, "phong", s);
  std::string all;
  for (const std::string& a : pov.approximations) all += a + "\n";
  EXPECT_NE(all.find("lights[1]: a spot light"), std::string::npos) << all;
  EXPECT_NE(all.find("lights[0]: distance attenuation"), std::string::npos) << all;
  EXPECT_NE(all.find("specular is not grey"), std::string::npos) << all;
  EXPECT_NE(pov.text.find(" phong "), std::string::npos);
}

class PovrayPeer : public test::WorkbenchTest {};

TEST_F(PovrayPeer, TracesTheGlassSphereWithinOneStepOfOursOnAverage) {
  ASSERT_FALSE(peers::find_povray().empty()) << "povray is not installed (./bootstrap.sh does)";
  const test::Outcome o = test::run_workbench(
      "povray --scene " + test::shipped_scene("raytrace_glass_sphere.json") +
      " --size 96x72 --raytrace whitted:shadows=filtered --repeat 1 --out " + path("out"));
  ASSERT_EQ(o.exit_code, 0) << o.output;
  const nlohmann::json doc = read_json("out/povray.json");
  for (int c = 0; c < 3; ++c)
    EXPECT_LE(doc["difference"]["mean_steps"][c].get<double>(), 1.0) << o.output;
  // What differs is a few pixels on the sphere's outline, where a ray meets an edge.
  EXPECT_LE(doc["difference"]["pixels_beyond_8_steps"].get<double>(), 0.01 * 96 * 72) << o.output;
  // The same shadow rays: POV-Ray tests one per lit point and light, as we do.
  const double ours = doc["ours"]["shadow"].get<double>(),
               theirs = doc["povray"]["shadow"].get<double>();
  EXPECT_NEAR(ours, theirs, 0.01 * theirs);
  // The same rays timed through our caster alone and through Embree (built in here).
  EXPECT_GT(doc["same_rays"]["rays"].get<double>(), 96.0 * 72.0);
  EXPECT_GT(doc["same_rays"]["our_caster_rays_per_second"].get<double>(), 0.0);
  EXPECT_GT(doc["same_rays"]["embree_rays_per_second"].get<double>(), 0.0);
  for (const char* file : {"scene.pov", "povray.png", "ours.png", "difference.png"})
    EXPECT_TRUE(std::filesystem::exists(dir_ / "out" / file)) << file;
}

TEST_F(PovrayPeer, RefusesAntiAliasingAndNoRayTracer) {
  for (const char* bad :
       {"--raytrace none", "--raytrace whitted:aa=adaptive", "--raytrace whitted:max-depth=-1"}) {
    const test::Outcome o =
        test::run_workbench("povray --scene " + test::shipped_scene("raytrace_glass_sphere.json") +
                            " " + bad + " --out " + path("out"));
    EXPECT_EQ(o.exit_code, 2) << bad << "\n" << o.output;
  }
}

}  // namespace
}  // namespace cgw
