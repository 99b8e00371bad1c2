// Whitted's ray tracer (raytrace/): the limits that stop it, the media a ray is in, total
// internal reflection, the background on a miss, primary rays from visibility against cast ones,
// anti-aliasing's counts, and bad input.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>

#include "accel/world_rays.h"
#include "frame/render_frame.h"
#include "pipeline/view_transform.h"
#include "raytrace/ray_tracer.h"
#include "raytrace/ray_tree_projection.h"
#include "scene/scene_loader.h"

namespace cgw {
namespace {

const std::filesystem::path kScenes = std::filesystem::path(CGW_SOURCE_DIR) / "scenes";

Scene small(const std::string& name, int width, int height) {
  Scene s = load_scene(kScenes / name);
  s.image.width = width;
  s.image.height = height;
  return s;
}

Frame traced(const Scene& scene, const std::string& raytrace) {
  Recipe r;
  r.set(Stage::raytrace, raytrace);
  return render_frame(scene, build_screen_scene(scene), r);
}

double counter(const Frame& f, const std::string& name) {
  return f.counters.has(name) ? f.counters.get(name) : 0.0;
}

// One ray through a scene, its tree recorded; brute-force caster, blinn, no shadows.
struct OneRay {
  explicit OneRay(const Scene& s, RaytraceSettings settings = {})
      : scene(s),
        caster(make_world_caster("brute-force", scene)),
        model(IlluminationRegistry::instance().get("blinn").create({})),
        lighting(scene_lighting(scene)) {
    settings.enabled = true;
    settings.shadows = RayShadows::none;
    tracer.emplace(scene, *caster, *model, lighting, settings, TexelLookup{});
  }
  RayTree trace(const glm::dvec3& origin, const glm::dvec3& direction) {
    RayTree tree;
    tracer->trace(WorldRay{origin, direction}, PixelSample{}, counts, &tree);
    return tree;
  }
  const Scene& scene;
  std::unique_ptr<WorldRayCaster> caster;
  std::unique_ptr<IlluminationModel> model;
  Lighting lighting;
  std::optional<RayTracer> tracer;
  RaytraceCounts counts;
};

// The refracted rays' (n1, n2) in the order cast, as their parents' hits record them.
std::vector<std::pair<double, double>> refractions(const RayTree& tree) {
  std::vector<std::pair<double, double>> out;
  for (const RayNode& n : tree.nodes) {
    if (n.kind != RayKind::refracted || n.end == RayEnd::by_depth || n.end == RayEnd::by_weight)
      continue;
    const RayNode& parent = tree.nodes[std::size_t(n.parent)];
    out.push_back({parent.n1, parent.n2});
  }
  return out;
}

Material glass(double ior, double kr = 0.0, double kt = 1.0) {
  Material m;
  m.name = "glass";
  m.ka = m.kd = glm::dvec3(0.0);
  m.kr = glm::dvec3(kr);
  m.kt = glm::dvec3(kt);
  m.ior = ior;
  return m;
}

void add_polygon(Scene& s, std::vector<glm::dvec3> vertices, int material) {
  Polygon p;
  p.id = PolygonId(s.polygons.size() + 1);
  p.vertices = std::move(vertices);
  p.material = material;
  p.object = 1;  // a face of a solid
  s.polygons.push_back(std::move(p));
}

// A right prism whose cross-section is the triangle (0,0), (2,0), (0,2) in x, y, from z = -1 to
// 1, every face wound outward.
Scene prism(double ior) {
  Scene s;
  s.source = "prism";
  s.materials.push_back(glass(ior));
  const double z0 = -1.0, z1 = 1.0;
  add_polygon(s, {{0, 0, z0}, {2, 0, z0}, {2, 0, z1}, {0, 0, z1}}, 0);  // y = 0, normal -y
  add_polygon(s, {{0, 0, z0}, {0, 0, z1}, {0, 2, z1}, {0, 2, z0}}, 0);  // x = 0, normal -x
  add_polygon(s, {{2, 0, z0}, {0, 2, z0}, {0, 2, z1}, {2, 0, z1}}, 0);  // x + y = 2
  add_polygon(s, {{0, 0, z0}, {0, 2, z0}, {2, 0, z0}}, 0);              // z = -1
  add_polygon(s, {{0, 0, z1}, {2, 0, z1}, {0, 2, z1}}, 0);              // z = 1
  return s;
}

// A glass slab 0.2 thick below y = 0, 20 wide.
Scene slab(double ior, double kr, double kt) {
  Scene s;
  s.source = "slab";
  s.materials.push_back(glass(ior, kr, kt));
  const double a = 10.0, y0 = -0.2, y1 = 0.0;
  add_polygon(s, {{-a, y1, -a}, {-a, y1, a}, {a, y1, a}, {a, y1, -a}}, 0);  // top, normal +y
  add_polygon(s, {{-a, y0, -a}, {a, y0, -a}, {a, y0, a}, {-a, y0, a}}, 0);  // bottom, -y
  add_polygon(s, {{-a, y0, -a}, {-a, y0, a}, {-a, y1, a}, {-a, y1, -a}}, 0);
  add_polygon(s, {{a, y0, -a}, {a, y1, -a}, {a, y1, a}, {a, y0, a}}, 0);
  add_polygon(s, {{-a, y0, -a}, {-a, y1, -a}, {a, y1, -a}, {a, y0, -a}}, 0);
  add_polygon(s, {{-a, y0, a}, {a, y0, a}, {a, y1, a}, {-a, y1, a}}, 0);
  return s;
}

TEST(Whitted, FacingMirrorsAreStoppedByDepthAtTheDefaultLimits) {
  const Frame f = traced(small("raytrace_facing_mirrors.json", 64, 48), "whitted");
  EXPECT_GT(counter(f, "raytrace/rays_at_depth_5"), 0.0);
  EXPECT_EQ(counter(f, "raytrace/rays_at_depth_6"), 0.0);
  EXPECT_GT(counter(f, "raytrace/stopped_by_depth"), 0.0);
  EXPECT_EQ(counter(f, "raytrace/stopped_by_weight"), 0.0);  // 0.9^6 is far above 0.004
}

TEST(Whitted, ARayBetweenFacingMirrorsIsStoppedByWeightAtBounce52WhenDepthAllowsMore) {
  // Perpendicular to mirrors of Kr 0.9 it bounces for ever: 0.9^52 = 0.00418 >= 0.004 > 0.9^53.
  const Scene scene = small("raytrace_facing_mirrors.json", 32, 24);
  RaytraceSettings s;
  s.max_depth = 64;
  OneRay one(scene, s);
  const RayTree tree = one.trace({0.0, 1.5, 2.0}, {-1.0, 0.0, 0.0});
  EXPECT_GT(one.counts.rays_at_depth[52], 0u);
  EXPECT_EQ(one.counts.rays_at_depth[53], 0u);
  EXPECT_EQ(one.counts.by_weight, 1u);
  EXPECT_EQ(one.counts.by_depth, 0u);
  EXPECT_EQ(tree.nodes.back().end, RayEnd::by_weight);
  EXPECT_EQ(tree.nodes.back().depth, 53);
  // At the default depth limit the same ray stops at bounce 5.
  OneRay shallow(scene);
  shallow.trace({0.0, 1.5, 2.0}, {-1.0, 0.0, 0.0});
  EXPECT_EQ(shallow.counts.by_depth, 1u);
  EXPECT_EQ(shallow.counts.reflected, 5u);
}

TEST(Whitted, PrimaryRaysFromVisibilityAndCastAgree) {
  for (const char* name : {"raytrace_glass_sphere.json", "raytrace_facing_mirrors.json",
                           "raytrace_cornell_box.json", "shading_spheres.json"}) {
    const Scene scene = small(name, 96, 72);
    const Frame a = traced(scene, "whitted");
    const Frame b = traced(scene, "whitted:primary=cast");
    ASSERT_EQ(a.color().size(), b.color().size());
    std::size_t close = 0;
    double sum = 0.0;
    for (std::size_t k = 0; k < a.color().size(); ++k) {
      const glm::vec3 d = glm::abs(a.color()[k] - b.color()[k]);
      const double m = std::max({d.x, d.y, d.z});
      close += m < 1e-4;
      sum += m;
    }
    const double n = double(a.color().size());
    EXPECT_GE(double(close) / n, 0.99) << name;
    EXPECT_LT(sum / n, 2e-3) << name;  // the rest: pixel centres on a silhouette or an edge
    EXPECT_EQ(counter(a, "raytrace/primary_rays"), counter(b, "raytrace/primary_rays"));
  }
}

TEST(Whitted, ARayThroughAGlassSphereEntersAndLeavesIt) {
  const Scene scene = small("raytrace_glass_sphere.json", 32, 24);
  OneRay one(scene);
  const glm::dvec3 eye = scene.camera.eye;
  const RayTree tree = one.trace(eye, glm::dvec3(0.0) - eye);  // at the centre
  const auto path = refractions(tree);
  ASSERT_GE(path.size(), 2u);
  EXPECT_EQ(path[0], std::make_pair(1.0, 1.5));
  EXPECT_EQ(path[1], std::make_pair(1.5, 1.0));
  EXPECT_TRUE(tree.nodes[0].entering);
}

TEST(Whitted, AnAirBubbleInWaterIsLeftIntoWaterNotAir) {
  const Scene scene = small("raytrace_air_bubble.json", 32, 24);
  OneRay one(scene);
  const glm::dvec3 eye = scene.camera.eye;
  const glm::dvec3 bubble = scene.surfaces[1].center;
  const RayTree tree = one.trace(eye, bubble - eye);
  const auto path = refractions(tree);
  ASSERT_GE(path.size(), 4u);
  EXPECT_EQ(path[0], std::make_pair(1.0, 1.33));  // into the water
  EXPECT_EQ(path[1], std::make_pair(1.33, 1.0));  // into the bubble
  EXPECT_EQ(path[2], std::make_pair(1.0, 1.33));  // out of the bubble, into water
  EXPECT_EQ(path[3], std::make_pair(1.33, 1.0));  // out of the water
}

TEST(Whitted, AGlassPrismReflectsTotallyAtItsHypotenuseBeyondTheCriticalAngle) {
  // Up through the face y = 0 at normal incidence, onto the hypotenuse at 45 degrees.
  for (const auto& [ior, reflects] : {std::pair{1.5, true}, {1.3, false}}) {
    const Scene scene = prism(ior);
    OneRay one(scene);
    const RayTree tree = one.trace({0.5, -1.0, 0.0}, {0.0, 1.0, 0.0});
    ASSERT_GE(tree.nodes.size(), 2u);
    EXPECT_EQ(one.counts.total_internal_reflections, reflects ? 1u : 0u) << ior;
    // The refracted ray inside met the hypotenuse (polygon 3).
    const RayNode& inside = tree.nodes[1];
    EXPECT_EQ(inside.kind, RayKind::refracted);
    EXPECT_EQ(inside.polygon, 3u);
    EXPECT_EQ(inside.total_internal_reflection, reflects);
    if (reflects) {
      // Reflected along -x, it leaves through the face x = 0 (polygon 2) into air.
      ASSERT_GE(tree.nodes.size(), 3u);
      const RayNode& mirrored = tree.nodes[2];
      EXPECT_EQ(mirrored.kind, RayKind::reflected);
      EXPECT_NEAR(glm::length(mirrored.direction - glm::dvec3(-1, 0, 0)), 0.0, 1e-12);
      EXPECT_EQ(mirrored.polygon, 2u);
      EXPECT_EQ(mirrored.n1, 1.5);
      EXPECT_EQ(mirrored.n2, 1.0);
    } else {
      EXPECT_NE(inside.n1, inside.n2);
      EXPECT_EQ(inside.n1, ior);  // leaving through the hypotenuse
    }
  }
}

TEST(Whitted, AGrazingRayLeavesAGlassSlabParallelToHowItCame) {
  for (double deg : {30.0, 85.0, 89.9}) {
    const Scene scene = slab(1.5, 0.0, 1.0);
    RaytraceSettings s;
    s.min_weight = 0.0;
    OneRay one(scene, s);
    const double a = deg * std::acos(-1.0) / 180.0;
    const glm::dvec3 d(std::sin(a), -std::cos(a), 0.0);
    const RayTree tree = one.trace(glm::dvec3(-5.0 * std::sin(a), 5.0 * std::cos(a), 0.0), d);
    // primary -> refracted (inside) -> refracted (out, below the slab)
    const RayNode* out = nullptr;
    for (const RayNode& n : tree.nodes) {
      if (n.kind == RayKind::refracted && n.depth == 2) out = &n;
    }
    ASSERT_NE(out, nullptr) << deg;
    EXPECT_NEAR(glm::length(out->direction - d), 0.0, 1e-12) << deg;
    EXPECT_LT(out->origin.y, -0.2 + 1e-12);
  }
}

TEST(Whitted, ExactFresnelDividesTheTransmittedLightWithoutLosingAny) {
  // Kr 0.1, Kt 0.9: the two children's coefficients add up to 1 at any angle.
  for (double deg : {0.0, 40.0, 75.0}) {
    const Scene scene = slab(1.5, 0.1, 0.9);
    RaytraceSettings s;
    s.fresnel = FresnelMode::exact;
    s.max_depth = 1;
    s.min_weight = 0.0;
    OneRay one(scene, s);
    const double a = deg * std::acos(-1.0) / 180.0;
    const glm::dvec3 d(std::sin(a), -std::cos(a), 0.0);
    const RayTree tree = one.trace(-3.0 * d, d);
    glm::dvec3 children(0.0), reflected(0.0);
    for (const RayNode& n : tree.nodes) {
      if (n.parent != 0) continue;
      children += n.throughput;
      if (n.kind == RayKind::reflected) reflected = n.throughput;
    }
    EXPECT_NEAR(children.x, 1.0, 1e-12) << deg;
    const double r = fresnel_exact(std::cos(a), 1.0, 1.5).reflected;
    EXPECT_NEAR(reflected.x, 0.1 + 0.9 * r, 1e-12) << deg;
  }
}

TEST(Whitted, ARayThatLeavesTheSceneSeesTheBackgroundNotBlack) {
  Scene scene = slab(1.5, 0.5, 0.0);  // an opaque half mirror
  scene.image.background = {0.2f, 0.4f, 0.6f};
  scene.materials[0].ka = scene.materials[0].kd = glm::dvec3(0.0);
  OneRay one(scene);
  const RayTree tree = one.trace({0.0, 1.0, 0.0}, {0.3, -1.0, 0.0});
  ASSERT_EQ(tree.nodes.size(), 2u);
  EXPECT_EQ(tree.nodes[1].end, RayEnd::missed);
  EXPECT_NEAR(tree.color.y, 0.5 * 0.4, 1e-7);  // no local term: Kr x background
  EXPECT_NEAR(tree.color.z, 0.5 * 0.6, 1e-7);
}

TEST(Whitted, AntiAliasingCountsItsSamples) {
  const Scene glass_sphere = small("raytrace_glass_sphere.json", 40, 30);
  const Frame uniform = traced(glass_sphere, "whitted:aa=uniform:samples=3");
  EXPECT_EQ(counter(uniform, "raytrace/samples"), 40.0 * 30.0 * 9.0);
  const Frame adaptive = traced(glass_sphere, "whitted:aa=adaptive");
  EXPECT_GT(counter(adaptive, "raytrace/aa_splits"), 0.0);
  EXPECT_EQ(counter(adaptive, "raytrace/samples"),
            41.0 * 31.0 + 5.0 * counter(adaptive, "raytrace/aa_splits"));
  // Where every corner sees the same (nothing at all), nothing is split.
  Scene empty = glass_sphere;
  empty.polygons.clear();
  empty.surfaces.clear();
  const Frame none = traced(empty, "whitted:aa=adaptive");
  EXPECT_EQ(counter(none, "raytrace/aa_splits"), 0.0);
  for (const glm::vec3& c : none.color()) EXPECT_EQ(c, empty.image.background);
}

TEST(Whitted, TwoThreadsDrawTheSameFrameAsOne) {
  const Scene scene = small("raytrace_cornell_box.json", 48, 48);
  const Frame one = traced(scene, "whitted");
  const Frame two = traced(scene, "whitted:threads=2");
  EXPECT_EQ(one.color(), two.color());
  EXPECT_EQ(one.raytraced->rays, two.raytraced->rays);
  EXPECT_EQ(counter(one, "raytrace/reflected_rays"), counter(two, "raytrace/reflected_rays"));
}

TEST(Whitted, TheReferenceIsWhittedTracedDeepWithTheSameOtherOptions) {
  Recipe r;
  r.set(Stage::raytrace, "whitted:fresnel=exact:max-depth=2");
  const Recipe ref = reference_recipe(r);
  EXPECT_EQ(ref.raytrace.name, "whitted");
  EXPECT_EQ(ref.raytrace.options.at("max-depth"), "32");
  EXPECT_EQ(std::stod(ref.raytrace.options.at("min-weight")), 1e-6);
  EXPECT_EQ(ref.raytrace.options.at("fresnel"), "exact");
  // Varying the stage from none measures against it too.
  EXPECT_EQ(reference_recipe(Recipe{}, Stage::raytrace).raytrace.name, "whitted");
  EXPECT_EQ(reference_recipe(Recipe{}).raytrace.name, "none");
}

TEST(Whitted, BadLimitsAreRefusedWithTheirRange) {
  Recipe r;
  for (const char* bad : {"whitted:max-depth=-1", "whitted:max-depth=65", "whitted:min-weight=nan",
                          "whitted:min-weight=-0.1", "whitted:samples=0", "whitted:aa=jitter",
                          "whitted:max-level=5"}) {
    EXPECT_THROW(r.set(Stage::raytrace, bad), UsageError) << bad;
  }
  try {
    r.set(Stage::raytrace, "whitted:max-depth=-1");
  } catch (const UsageError& e) {
    EXPECT_NE(std::string(e.what()).find("max-depth"), std::string::npos) << e.what();
  }
  // An index of refraction of 0 or less is the scene file's error, named with its place.
  const std::string text =
      R"({"materials": [{"name": "bad", "ior": 0}], "polygons": [{"vertices": [[0,0,0],[1,0,0],[0,1,0]], "material": "bad"}]})";
  try {
    parse_scene(text, "bad.json", ".");
    ADD_FAILURE() << "ior 0 was accepted";
  } catch (const SceneError& e) {
    EXPECT_NE(std::string(e.what()).find("materials[0].ior"), std::string::npos) << e.what();
  }
}

TEST(SurfaceBuffer, FindsEachPolygonsScreenFormByIdWhenEarlierOnesWereDropped) {
  // The facing mirrors' camera has a polygon outside its view, so the screen scene holds fewer
  // polygons than the scene: every pixel's position must still lie on its own polygon, where the
  // eye ray meets it.
  const Scene scene = small("raytrace_facing_mirrors.json", 64, 48);
  const ScreenScene screen = build_screen_scene(scene);
  ASSERT_LT(screen.polygons.size(), scene.polygons.size());
  const Frame f = render_frame(scene, screen, [] {
    Recipe r;
    r.set(Stage::shading, "phong");
    return r;
  }());
  const auto caster = make_world_caster("brute-force", scene);
  const glm::dmat4 eye_to_world = glm::inverse(screen.view.view);
  std::size_t checked = 0;
  for (int j = 0; j < 48; ++j) {
    for (int i = 0; i < 64; ++i) {
      const std::size_t k = f.surface.ids.size() ? std::size_t(j) * 64 + std::size_t(i) : 0;
      if (f.surface.ids[k] == kBackgroundId) continue;
      const EyeRay eye = eye_ray_through(screen.view, i + 0.5, j + 0.5);
      WorldRayCounts counts;
      const auto hit =
          caster->closest(WorldRay{glm::dvec3(eye_to_world * glm::dvec4(eye.origin, 1.0)),
                                   glm::dvec3(eye_to_world * glm::dvec4(eye.direction, 0.0)),
                                   scene.camera.near, scene.camera.far},
                          counts);
      if (!hit || hit->polygon != f.surface.ids[k]) continue;  // an edge's tie
      EXPECT_NEAR(glm::length(hit->point - f.surface.position[k]), 0.0, 1e-6) << i << "," << j;
      ++checked;
    }
  }
  EXPECT_GT(checked, 1000u);
}

TEST(RayTreeProjection, ThePrimaryRayIsAPointOnItsPixelAndWhatIsBehindTheEyeIsCut) {
  const Scene scene = small("raytrace_glass_sphere.json", 160, 120);
  const ScreenScene screen = build_screen_scene(scene);
  Recipe r;
  r.set(Stage::raytrace, "whitted");
  const Frame f = render_frame(scene, screen, r);
  const RayTree tree = ray_tree_at(scene, screen, f, 80, 55);
  const auto segments = project_ray_tree(tree, screen.view, 10.0);
  ASSERT_FALSE(segments.empty());
  // Seen from the eye, the primary ray is the pixel centre itself.
  EXPECT_EQ(segments[0].kind, RayKind::primary);
  for (const glm::dvec2& p : {segments[0].a, segments[0].b}) {
    EXPECT_NEAR(p.x, 80.5, 1e-6);
    EXPECT_NEAR(p.y, 55.5, 1e-6);
  }
  // A ray towards the eye's back is cut at the near plane, and one wholly behind it is dropped.
  RayTree behind;
  RayNode towards;
  towards.origin = glm::dvec3(0.0);
  towards.direction = glm::normalize(scene.camera.eye - glm::dvec3(0.0));
  towards.t = 2.0 * glm::length(scene.camera.eye);
  towards.kind = RayKind::reflected;
  behind.nodes.push_back(towards);
  RayNode back = towards;
  back.origin = scene.camera.eye + towards.direction;
  behind.nodes.push_back(back);
  const auto cut = project_ray_tree(behind, screen.view, 10.0);
  ASSERT_EQ(cut.size(), 1u);
  EXPECT_TRUE(std::isfinite(cut[0].b.x) && std::isfinite(cut[0].b.y));
}

}  // namespace
}  // namespace cgw
