// 1,000 seeded random scenes of overlapping and interpenetrating polygons: every exact
// visibility algorithm gives the reference's id buffer, pixel for pixel.
#include <gtest/gtest.h>

#include <random>

#include "measure/visibility_experiment.h"
#include "pipeline/screen_scene.h"

namespace cgw {
namespace {

constexpr int kScenes = 1000;
constexpr std::uint32_t kSeed = 20261213;

Scene random_scene(std::mt19937& rng) {
  std::uniform_int_distribution<int> side(17, 64);
  std::uniform_int_distribution<int> count(3, 10);
  std::uniform_real_distribution<double> centre(-1.5, 1.5);
  std::uniform_real_distribution<double> unit(-1.0, 1.0);
  std::uniform_real_distribution<double> size(0.3, 1.6);
  Scene s;
  s.source = "random";
  s.image.width = side(rng);
  s.image.height = side(rng);
  s.camera.eye = {0, 0, 5};
  s.camera.near = 1.0;
  s.camera.far = 20.0;
  s.camera.fovy_deg = 50.0;
  const int n = count(rng);
  for (int k = 0; k < n; ++k) {
    Polygon p;
    p.id = static_cast<PolygonId>(k + 1);
    const glm::dvec3 c{centre(rng), centre(rng), centre(rng)};
    // Two random in-plane directions make every polygon planar by construction.
    const glm::dvec3 u = glm::normalize(glm::dvec3{unit(rng), unit(rng), unit(rng)}) * size(rng);
    glm::dvec3 v = glm::cross(u, glm::dvec3{unit(rng), unit(rng), unit(rng)});
    if (glm::length(v) < 1e-3) v = glm::cross(u, glm::dvec3{0, 0, 1});
    v = glm::normalize(v) * size(rng);
    if (rng() % 2 == 0) {
      p.vertices = {c - u - v, c + u - v, c + u + v, c - u + v};
    } else {
      p.vertices = {c - u, c + u * 0.5 - v, c + v * 0.8};
    }
    s.polygons.push_back(p);
  }
  return s;
}

TEST(RandomScenes, EveryExactAlgorithmMatchesTheReferenceOnAThousandScenes) {
  std::vector<const VisibilityAlgorithmInfo*> exact;
  for (const VisibilityAlgorithmInfo& info : VisibilityRegistry::instance().all()) {
    if (info.exact) exact.push_back(&info);
  }
  ASSERT_GE(exact.size(), 1u);
  std::mt19937 rng(kSeed);
  std::uint64_t pixels = 0;
  for (int k = 0; k < kScenes; ++k) {
    const Scene scene = random_scene(rng);
    const VisibilityExperiment e =
        run_visibility_experiment(build_screen_scene(scene), exact, {}, 1);
    for (const VisibilityResult& r : e.results) {
      ASSERT_EQ(r.error.pixels_differing, 0u) << r.run.algorithm << " on random scene " << k;
    }
    pixels += e.reference.pixel_count();
  }
  EXPECT_GT(pixels, 1'000'000u);
}

TEST(RandomScenes, Float32ZBufferDiffersOnlyAtRareNearTies) {
  // Float32 depth is not exact: where two planes cross, a pixel centre whose depths are closer
  // than one float step goes to the lower id. That is a property to measure, not a bug.
  std::mt19937 rng(kSeed);
  std::uint64_t differing = 0, pixels = 0;
  const auto zbuffer = select_visibility_algorithms("zbuffer");
  for (int k = 0; k < kScenes; ++k) {
    const Scene scene = random_scene(rng);
    const VisibilityExperiment e =
        run_visibility_experiment(build_screen_scene(scene), zbuffer, {}, 1);
    differing += e.results[0].error.pixels_differing;
    pixels += e.reference.pixel_count();
  }
  RecordProperty("float32_pixels_differing", std::to_string(differing));
  EXPECT_LT(static_cast<double>(differing) / static_cast<double>(pixels), 1e-4);
}

}  // namespace
}  // namespace cgw
