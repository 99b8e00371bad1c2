// The scene loader: what it accepts, the defaults it fills in, and how it names what is wrong.
// Most cases parse text in memory; files are written to a fresh temporary directory.
#include "scene/scene_loader.h"

#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <random>
#include <string>
#include <string_view>

#include "scene/scene.h"

namespace cgw {
namespace {

constexpr std::string_view kSource = "test.json";
constexpr double kTolerance = 1e-12;

Scene parse(std::string_view text, const SceneLimits& limits = {},
            const std::filesystem::path& base_dir = std::filesystem::temp_directory_path()) {
  return parse_scene(text, std::string(kSource), base_dir, limits);
}

// The SceneError that parsing `text` throws (the test fails if there is none).
SceneError parse_error(
    std::string_view text, const SceneLimits& limits = {},
    const std::filesystem::path& base_dir = std::filesystem::temp_directory_path()) {
  try {
    parse(text, limits, base_dir);
  } catch (const SceneError& error) {
    return error;
  }
  ADD_FAILURE() << "no SceneError for:\n" << text;
  return SceneError("", "", "");
}

SceneError load_error(const std::filesystem::path& path, const SceneLimits& limits = {}) {
  try {
    load_scene(path, limits);
  } catch (const SceneError& error) {
    return error;
  }
  ADD_FAILURE() << "no SceneError for " << path;
  return SceneError("", "", "");
}

::testing::AssertionResult Contains(const std::string& text, std::string_view part) {
  if (text.find(part) != std::string::npos) return ::testing::AssertionSuccess();
  return ::testing::AssertionFailure() << '"' << text << "\" does not contain \"" << part << '"';
}

void ExpectNear(const glm::dvec3& actual, const glm::dvec3& expected) {
  for (glm::length_t i = 0; i < 3; ++i) EXPECT_NEAR(actual[i], expected[i], kTolerance) << i;
}

// A directory of its own for each test, removed afterwards.
class TempDir {
 public:
  TempDir() {
    const auto* test = ::testing::UnitTest::GetInstance()->current_test_info();
    path_ = std::filesystem::temp_directory_path() / ("cgw_scene_" + std::string(test->name()) +
                                                      "_" + std::to_string(std::random_device{}()));
    std::filesystem::create_directories(path_);
  }
  ~TempDir() {
    std::error_code ignored;
    std::filesystem::remove_all(path_, ignored);
  }
  TempDir(const TempDir&) = delete;
  TempDir& operator=(const TempDir&) = delete;

  const std::filesystem::path& path() const { return path_; }

  std::filesystem::path write(const std::string& name, std::string_view text) const {
    const std::filesystem::path file = path_ / name;
    std::filesystem::create_directories(file.parent_path());
    std::ofstream(file, std::ios::binary) << text;
    return file;
  }

 private:
  std::filesystem::path path_;
};

constexpr std::string_view kQuadObj =
    "v 0 0 0\nv 1 0 0\nv 1 1 0\nv 0 1 0\n"
    "vt 0 0\nvt 1 0\nvt 1 1\nvt 0 1\n"
    "vn 0 0 1\n"
    "f 1/1/1 2/2/1 3/3/1 4/4/1\n"
    "f 1 2 3\n";

// ---- Error format ----------------------------------------------------------------------------

TEST(SceneLoader, ErrorReadsFileThenLocationThenMessage) {
  EXPECT_STREQ(SceneError("a.json", "camera.fovy", "too wide").what(),
               "a.json: camera.fovy: too wide");
  EXPECT_STREQ(SceneError("a.json", "", "cannot be opened").what(), "a.json: cannot be opened");
}

TEST(SceneLoader, ReportsLineAndColumnOfMalformedJson) {
  const SceneError e = parse_error("{\n  \"image\": {\"width\": 10,}\n}");
  EXPECT_EQ(e.file(), kSource);
  EXPECT_EQ(e.location(), "line 2, column 25");
  EXPECT_TRUE(Contains(e.message(), "unexpected '}'; expected string literal"));
  EXPECT_FALSE(Contains(e.message(), "json.exception"));
}

TEST(SceneLoader, CountsColumnsInCharactersNotBytes) {
  const SceneError e = parse_error("{\"description\": \"\xC3\xA9t\xC3\xA9\" x}");
  EXPECT_EQ(e.location(), "line 1, column 23");  // 25 if bytes were counted
}

TEST(SceneLoader, ReportsUnexpectedEndOfInputJustPastTheLastCharacter) {
  const SceneError e = parse_error("{\"image\": {");
  EXPECT_EQ(e.location(), "line 1, column 12");
  EXPECT_TRUE(Contains(e.message(), "unexpected end of input"));
}

TEST(SceneLoader, RejectsTopLevelThatIsNotAnObject) {
  const SceneError e = parse_error("[]");
  EXPECT_EQ(e.location(), "");
  EXPECT_EQ(
      std::string(e.what()),
      "test.json: expected the scene to be a JSON object { ... }, got an array of 0 elements");
}

TEST(SceneLoader, RejectsDuplicateKeys) {
  const SceneError e = parse_error(R"({"camera": {"fovy": 30, "fovy": 40}})");
  EXPECT_EQ(e.location(), "camera.fovy");
  EXPECT_TRUE(Contains(e.message(), "duplicate key \"fovy\""));
}

TEST(SceneLoader, RejectsExcessiveNesting) {
  const std::string deep = "{\"description\": " + std::string(40, '[') + std::string(40, ']') + "}";
  const SceneError e = parse_error(deep);
  EXPECT_TRUE(Contains(e.location(), "description[0][0]"));
  EXPECT_TRUE(Contains(e.message(), "nested more than 32 levels deep"));
}

// ---- Types and keys --------------------------------------------------------------------------

constexpr std::string_view kThreeTrianglesThenBadVertex = R"({"polygons": [
  {"vertices": [[0, 0, 0], [1, 0, 0], [0, 1, 0]]},
  {"vertices": [[0, 0, 0], [1, 0, 0], [0, 1, 0]]},
  {"vertices": [[0, 0, 0], [1, 0, 0], [0, 1, 0]]},
  {"vertices": [[0, 0, 0], "one zero zero", [0, 1, 0]]}
]})";

TEST(SceneLoader, ReportsPathAndTypeOfWronglyTypedValue) {
  const SceneError e = parse_error(kThreeTrianglesThenBadVertex);
  EXPECT_EQ(e.location(), "polygons[3].vertices[1]");
  EXPECT_EQ(e.message(), "expected an array of 3 numbers [x, y, z], got a string");
}

TEST(SceneLoader, ReportsPathOfWronglyTypedComponent) {
  const SceneError e = parse_error(R"({"camera": {"eye": [0, true, 5]}})");
  EXPECT_EQ(e.location(), "camera.eye[1]");
  EXPECT_EQ(e.message(), "expected a number, got true");
}

TEST(SceneLoader, SuggestsClosestKeyForMisspeltKey) {
  const SceneError e = parse_error(R"({"camera": {"fovv": 30}})");
  EXPECT_EQ(e.location(), "camera.fovv");
  EXPECT_EQ(e.message(), "unknown key \"fovv\"; did you mean \"fovy\"?");
}

TEST(SceneLoader, SuggestsTopLevelSectionForMisspeltSection) {
  const SceneError e = parse_error(R"({"polygon": []})");
  EXPECT_EQ(e.location(), "polygon");
  EXPECT_TRUE(Contains(e.message(), "did you mean \"polygons\"?"));
}

TEST(SceneLoader, ListsValidKeysWhenNoKeyIsClose) {
  const SceneError e = parse_error(R"({"image": {"colour_depth": 8}})");
  EXPECT_EQ(e.location(), "image.colour_depth");
  EXPECT_EQ(e.message(),
            "unknown key \"colour_depth\"; valid keys here are \"width\", \"height\", "
            "\"background\"");
}

TEST(SceneLoader, RejectsNumberThatOverflowsDoubleNamingItsPath) {
  const SceneError e =
      parse_error(R"({"polygons": [{"vertices": [[0, 0, 0], [1, 0, 1e999], [0, 1, 0]]}]})");
  EXPECT_EQ(e.location(), "polygons[0].vertices[1][2]");
  EXPECT_TRUE(Contains(e.message(), "number 1e999 is beyond the range of a double"));
}

TEST(SceneLoader, RejectsCoordinateBeyondMaxAbsCoordinate) {
  const SceneError e = parse_error(R"({"camera": {"target": [0, -2e12, 0]}})");
  EXPECT_EQ(e.location(), "camera.target[1]");
  EXPECT_EQ(e.message(), "-2e+12 is beyond max_abs_coordinate = 1e+12");
}

TEST(SceneLoader, RejectsColourComponentOutsideUnitRange) {
  const SceneError e = parse_error(R"({"image": {"background": [0.5, 1.5, 0]}})");
  EXPECT_EQ(e.location(), "image.background[1]");
  EXPECT_EQ(e.message(), "colour component 1.5 is outside [0, 1]");
}

TEST(SceneLoader, RejectsNonIntegerImageSideButAcceptsIntegralFloats) {
  const SceneError e = parse_error(R"({"image": {"height": 240.5}})");
  EXPECT_EQ(e.location(), "image.height");
  EXPECT_EQ(e.message(), "expected an integer, got the number 240.5");
  EXPECT_EQ(parse(R"({"image": {"height": 2.4e2}})").image.height, 240);
}

// ---- Image and camera ------------------------------------------------------------------------

TEST(SceneLoader, AppliesDocumentedDefaultsWhenKeysAreMissing) {
  const Scene scene = parse("{}");
  const ImageSpec image;
  const Camera camera;
  EXPECT_EQ(scene.source, kSource);
  EXPECT_EQ(scene.description, "");
  EXPECT_EQ(scene.image.width, image.width);
  EXPECT_EQ(scene.image.height, image.height);
  EXPECT_EQ(scene.image.background, image.background);
  EXPECT_EQ(scene.camera.projection, camera.projection);
  EXPECT_EQ(scene.camera.eye, camera.eye);
  EXPECT_EQ(scene.camera.target, camera.target);
  EXPECT_EQ(scene.camera.up, camera.up);
  EXPECT_EQ(scene.camera.fovy_deg, camera.fovy_deg);
  EXPECT_EQ(scene.camera.ortho_height, camera.ortho_height);
  EXPECT_EQ(scene.camera.near, camera.near);
  EXPECT_EQ(scene.camera.far, camera.far);
  EXPECT_TRUE(scene.polygons.empty());
  EXPECT_TRUE(scene.warnings.empty());
  EXPECT_EQ(scene.dropped_zero_area, 0);

  // A partly given section keeps the defaults of the keys it leaves out.
  const Scene partial = parse(R"({"image": {"width": 64}, "camera": {"fovy": 30}})");
  EXPECT_EQ(partial.image.width, 64);
  EXPECT_EQ(partial.image.height, image.height);
  EXPECT_EQ(partial.camera.fovy_deg, 30.0);
  EXPECT_EQ(partial.camera.eye, camera.eye);
}

TEST(SceneLoader, ReadsEveryImageAndCameraKey) {
  const Scene scene = parse(R"({
    "description": "a test",
    "image": {"width": 64, "height": 32, "background": [1, 0.5, 0]},
    "camera": {"projection": "orthographic", "eye": [1, 2, 3], "target": [0, 0, -1],
               "up": [0, 0, 1], "fovy": 60, "height": 7.5, "near": 0.25, "far": 9}})");
  EXPECT_EQ(scene.description, "a test");
  EXPECT_EQ(scene.image.width, 64);
  EXPECT_EQ(scene.image.height, 32);
  EXPECT_EQ(scene.image.background, glm::vec3(1.0f, 0.5f, 0.0f));
  EXPECT_EQ(scene.camera.projection, Projection::orthographic);
  EXPECT_EQ(scene.camera.eye, glm::dvec3(1, 2, 3));
  EXPECT_EQ(scene.camera.target, glm::dvec3(0, 0, -1));
  EXPECT_EQ(scene.camera.up, glm::dvec3(0, 0, 1));
  EXPECT_EQ(scene.camera.fovy_deg, 60.0);
  EXPECT_EQ(scene.camera.ortho_height, 7.5);
  EXPECT_EQ(scene.camera.near, 0.25);
  EXPECT_EQ(scene.camera.far, 9.0);
}

TEST(SceneLoader, RejectsImageSideOverLimit) {
  const SceneError e = parse_error(R"({"image": {"width": 10000}})");
  EXPECT_EQ(e.location(), "image.width");
  EXPECT_EQ(e.message(), "expected an integer from 1 to max_image_side = 8192, got 10000");
}

TEST(SceneLoader, RejectsEyeEqualToTarget) {
  const SceneError e = parse_error(R"({"camera": {"eye": [1, 1, 1], "target": [1, 1, 1]}})");
  EXPECT_EQ(e.location(), "camera");
  EXPECT_TRUE(Contains(e.message(), "eye and target are the same point"));
}

TEST(SceneLoader, RejectsUpParallelToViewDirection) {
  const SceneError e = parse_error(R"({"camera": {"eye": [0, 5, 0], "target": [0, 0, 0]}})");
  EXPECT_EQ(e.location(), "camera.up");
  EXPECT_TRUE(Contains(e.message(), "up is parallel to the view direction"));
}

TEST(SceneLoader, RejectsNearNotLessThanFar) {
  const SceneError e = parse_error(R"({"camera": {"near": 10, "far": 10}})");
  EXPECT_EQ(e.location(), "camera.far");
  EXPECT_EQ(e.message(), "far (10) must be greater than near (10)");
  EXPECT_EQ(parse_error(R"({"camera": {"near": 0}})").location(), "camera.near");
}

TEST(SceneLoader, RejectsFieldOfViewOutsideOpenRange) {
  for (const char* fovy : {"0", "180", "-5"}) {
    const SceneError e = parse_error(std::string(R"({"camera": {"fovy": )") + fovy + "}}");
    EXPECT_EQ(e.location(), "camera.fovy") << fovy;
    EXPECT_TRUE(Contains(e.message(), "strictly between 0 and 180 degrees")) << fovy;
  }
}

TEST(SceneLoader, RejectsUnknownProjectionName) {
  const SceneError e = parse_error(R"({"camera": {"projection": "fisheye"}})");
  EXPECT_EQ(e.location(), "camera.projection");
  EXPECT_EQ(e.message(),
            "unknown projection \"fisheye\"; expected \"perspective\" or \"orthographic\"");
}

// ---- Polygons --------------------------------------------------------------------------------

TEST(SceneLoader, ReadsPolygonVerticesAttributesAndName) {
  const Scene scene = parse(R"({"polygons": [{
    "name": "sign", "color": [0.5, 0.25, 1],
    "vertices": [[0, 0, 0], [1, 0, 0], [1, 1, 0], [0, 1, 0]],
    "vertex_colors": [[1, 0, 0], [0, 1, 0], [0, 0, 1], [1, 1, 1]],
    "uvs": [[0, 0], [1, 0], [1, 1], [0, 1]],
    "normals": [[0, 0, 1], [0, 0, 1], [0, 0, 1], [0, 0, 1]]}]})");
  ASSERT_EQ(scene.polygons.size(), 1u);
  const Polygon& p = scene.polygons[0];
  EXPECT_EQ(p.id, 1u);
  EXPECT_EQ(p.name, "sign");
  EXPECT_EQ(p.origin, "polygons[0]");
  EXPECT_EQ(p.color, glm::vec3(0.5f, 0.25f, 1.0f));
  ASSERT_EQ(p.vertices.size(), 4u);
  EXPECT_EQ(p.vertices[2], glm::dvec3(1, 1, 0));
  ASSERT_EQ(p.vertex_colors.size(), 4u);
  EXPECT_EQ(p.vertex_colors[1], glm::vec3(0, 1, 0));
  ASSERT_EQ(p.uvs.size(), 4u);
  EXPECT_EQ(p.uvs[2], glm::dvec2(1, 1));
  ASSERT_EQ(p.normals.size(), 4u);
  EXPECT_EQ(p.normals[3], glm::dvec3(0, 0, 1));
}

TEST(SceneLoader, RejectsPolygonWithFewerThanThreeVertices) {
  const SceneError e = parse_error(R"({"polygons": [{"vertices": [[0, 0, 0], [1, 0, 0]]}]})");
  EXPECT_EQ(e.location(), "polygons[0].vertices");
  EXPECT_EQ(e.message(), "a polygon needs at least 3 vertices, got 2");
}

TEST(SceneLoader, RejectsPolygonWithoutVertices) {
  const SceneError e = parse_error(R"({"polygons": [{"color": [1, 1, 1]}]})");
  EXPECT_EQ(e.location(), "polygons[0]");
  EXPECT_EQ(e.message(), "missing required key \"vertices\"");
}

TEST(SceneLoader, RejectsVertexCountOverLimit) {
  SceneLimits limits;
  limits.max_vertices_per_polygon = 4;
  const SceneError e = parse_error(
      R"({"polygons": [{"vertices": [[0, 0, 0], [2, 0, 0], [3, 1, 0], [1, 2, 0], [-1, 1, 0]]}]})",
      limits);
  EXPECT_EQ(e.location(), "polygons[0].vertices");
  EXPECT_EQ(e.message(), "a polygon may have at most max_vertices_per_polygon = 4 vertices, got 5");
}

TEST(SceneLoader, RejectsAttributeListsThatDoNotMatchVertexCount) {
  const SceneError e = parse_error(
      R"({"polygons": [{"vertices": [[0, 0, 0], [1, 0, 0], [0, 1, 0]], "uvs": [[0, 0], [1, 0]]}]})");
  EXPECT_EQ(e.location(), "polygons[0].uvs");
  EXPECT_EQ(e.message(), "has 2 entries, but the polygon has 3 vertices; give one per vertex");
}

TEST(SceneLoader, RejectsNonPlanarPolygonStatingDeviationAndTolerance) {
  // The fourth corner of a unit square lifted by 0.1: Newell's plane splits the difference, so
  // every vertex lies 0.025 from it, relative to the extent sqrt(2.01).
  const SceneError e = parse_error(
      R"({"polygons": [{"vertices": [[0, 0, 0], [1, 0, 0], [1, 1, 0.1], [0, 1, 0]]}]})");
  EXPECT_EQ(e.location(), "polygons[0]");
  EXPECT_TRUE(Contains(e.message(), "polygon is not planar: a vertex lies 0.0249"));
  EXPECT_TRUE(Contains(e.message(), "planarity_tolerance is 1e-06"));
}

TEST(SceneLoader, AcceptsPolygonWithinPlanarityTolerance) {
  const Scene scene =
      parse(R"({"polygons": [{"vertices": [[0, 0, 0], [1, 0, 0], [1, 1, 1e-9], [0, 1, 0]]}]})");
  EXPECT_EQ(scene.polygons.size(), 1u);
}

TEST(SceneLoader, DropsZeroAreaPolygonsCountsThemAndWarns) {
  const Scene scene = parse(R"({"polygons": [
    {"vertices": [[0, 0, 0], [1, 1, 1], [2, 2, 2]]},
    {"vertices": [[0, 0, 0], [1, 0, 0], [0, 1, 0]]},
    {"vertices": [[5, 5, 5], [5, 5, 5], [5, 5, 5], [5, 5, 5]]},
    {"vertices": [[0, 0, 1], [1, 0, 1], [0, 1, 1]]}
  ]})");
  EXPECT_EQ(scene.dropped_zero_area, 2);
  ASSERT_EQ(scene.warnings.size(), 2u);
  EXPECT_EQ(scene.warnings[0], "polygons[0]: zero area (collinear or repeated vertices); dropped");
  EXPECT_TRUE(Contains(scene.warnings[1], "polygons[2]: zero area"));
  // The survivors are numbered densely: dropped polygons get no id.
  ASSERT_EQ(scene.polygons.size(), 2u);
  EXPECT_EQ(scene.polygons[0].id, 1u);
  EXPECT_EQ(scene.polygons[0].origin, "polygons[1]");
  EXPECT_EQ(scene.polygons[1].id, 2u);
  EXPECT_EQ(scene.polygons[1].origin, "polygons[3]");
}

TEST(SceneLoader, RejectsPolygonCountOverLimitWhileExpandingMeshes) {
  SceneLimits limits;
  limits.max_polygons = 2;
  const SceneError e = parse_error(R"({"meshes": [{"triangles": [
    [[0, 0, 0], [1, 0, 0], [0, 1, 0]],
    [[0, 0, 1], [1, 0, 1], [0, 1, 1]],
    [[0, 0, 2], [1, 0, 2], [0, 1, 2]],
    [[0, 0, 3], [1, 0, 3], [0, 1, 3]]]}]})",
                                   limits);
  EXPECT_EQ(e.location(), "meshes[0].triangles[2]");
  EXPECT_EQ(e.message(), "the scene has more than max_polygons = 2 polygons");
}

// ---- Ids and colours -------------------------------------------------------------------------

TEST(SceneLoader, NumbersPolygonsInFileOrderWithMeshesFirstWhenWrittenFirst) {
  constexpr std::string_view kMeshes =
      R"("meshes": [{"triangles": [[[0, 0, 0], [1, 0, 0], [0, 1, 0]],
                                  [[0, 0, 1], [1, 0, 1], [0, 1, 1]]]}])";
  constexpr std::string_view kPolygons =
      R"("polygons": [{"vertices": [[0, 0, 2], [1, 0, 2], [0, 1, 2]]}])";

  const Scene meshes_first =
      parse("{" + std::string(kMeshes) + ", " + std::string(kPolygons) + "}");
  ASSERT_EQ(meshes_first.polygons.size(), 3u);
  EXPECT_EQ(meshes_first.polygons[0].origin, "meshes[0].triangles[0]");
  EXPECT_EQ(meshes_first.polygons[1].origin, "meshes[0].triangles[1]");
  EXPECT_EQ(meshes_first.polygons[2].origin, "polygons[0]");

  const Scene polygons_first =
      parse("{" + std::string(kPolygons) + ", " + std::string(kMeshes) + "}");
  ASSERT_EQ(polygons_first.polygons.size(), 3u);
  EXPECT_EQ(polygons_first.polygons[0].origin, "polygons[0]");
  EXPECT_EQ(polygons_first.polygons[1].origin, "meshes[0].triangles[0]");

  for (const Scene* scene : {&meshes_first, &polygons_first}) {
    for (std::size_t i = 0; i < scene->polygons.size(); ++i) {
      EXPECT_EQ(scene->polygons[i].id, i + 1);
    }
  }
}

TEST(SceneLoader, ColoursUncolouredPolygonsFromThePaletteByIdAndKeepsGivenColours) {
  const Scene scene = parse(R"({"polygons": [
    {"vertices": [[0, 0, 0], [1, 0, 0], [0, 1, 0]]},
    {"vertices": [[0, 0, 1], [1, 0, 1], [0, 1, 1]], "color": [0, 0, 0]},
    {"vertices": [[0, 0, 2], [1, 0, 2], [0, 1, 2]]}]})");
  ASSERT_EQ(scene.polygons.size(), 3u);
  EXPECT_EQ(scene.polygons[0].color, default_polygon_color(1));
  EXPECT_EQ(scene.polygons[1].color, glm::vec3(0.0f));
  EXPECT_EQ(scene.polygons[2].color, default_polygon_color(3));
  EXPECT_NE(scene.polygons[0].color, scene.polygons[2].color);
}

TEST(SceneLoader, DefaultPolygonColorsAreDeterministicDistinctAndInRange) {
  constexpr PolygonId kChecked = 1000;
  constexpr PolygonId kNeighbours = 16;
  constexpr float kMinDifference = 0.05f;  // in the channel that differs most
  for (PolygonId id = 1; id <= kChecked; ++id) {
    const glm::vec3 c = default_polygon_color(id);
    EXPECT_EQ(c, default_polygon_color(id));
    for (glm::length_t i = 0; i < 3; ++i) {
      EXPECT_GE(c[i], 0.25f) << id;
      EXPECT_LE(c[i], 0.95f) << id;
    }
  }
  for (PolygonId a = 1; a <= kNeighbours; ++a) {
    for (PolygonId b = a + 1; b <= kNeighbours; ++b) {
      const glm::vec3 d = glm::abs(default_polygon_color(a) - default_polygon_color(b));
      EXPECT_GT(std::max({d.r, d.g, d.b}), kMinDifference) << a << " vs " << b;
    }
  }
}

// ---- Meshes ----------------------------------------------------------------------------------

TEST(SceneLoader, AppliesMeshTransformScaleThenRotateThenTranslate) {
  const Scene scene = parse(R"({"meshes": [
    {"triangles": [[[1, 0, 0], [0, 1, 0], [0, 0, 1]]],
     "transform": {"scale": 2, "rotate": [0, 0, 90], "translate": [10, 0, 0]}},
    {"triangles": [[[1, 0, 0], [0, 1, 0], [0, 0, 1]]],
     "transform": {"rotate": [90, 90, 0]}},
    {"triangles": [[[1, 0, 0], [0, 1, 0], [0, 0, 1]]],
     "transform": {"scale": [1, 2, 3]}}]})");
  ASSERT_EQ(scene.polygons.size(), 3u);
  // Scaled to (2, 0, 0), turned a quarter about z to (0, 2, 0), then moved.
  ExpectNear(scene.polygons[0].vertices[0], {10, 2, 0});
  // X first: (0, 1, 0) turns to (0, 0, 1), which Y then turns to (1, 0, 0). (Y first would
  // leave it alone and X would give (0, 0, 1).)
  ExpectNear(scene.polygons[1].vertices[1], {1, 0, 0});
  ExpectNear(scene.polygons[2].vertices[2], {0, 0, 3});
}

TEST(SceneLoader, AppliesRowMajorMatrixTransform) {
  const Scene scene = parse(R"({"meshes": [{"triangles": [[[1, 2, 3], [2, 2, 3], [1, 3, 3]]],
    "transform": {"matrix": [0, -1, 0, 5,
                             1,  0, 0, 6,
                             0,  0, 1, 7,
                             0,  0, 0, 1]}}]})");
  ASSERT_EQ(scene.polygons.size(), 1u);
  // x' = -y + 5, y' = x + 6, z' = z + 7.
  ExpectNear(scene.polygons[0].vertices[0], {3, 7, 10});
}

TEST(SceneLoader, RejectsTransformGivingBothMatrixAndComponents) {
  const SceneError e = parse_error(R"({"meshes": [{"triangles": [],
    "transform": {"translate": [1, 0, 0],
                  "matrix": [1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1]}}]})");
  EXPECT_EQ(e.location(), "meshes[0].transform");
  EXPECT_TRUE(Contains(e.message(), "not both"));
}

TEST(SceneLoader, RejectsSingularOrProjectiveTransform) {
  const SceneError singular =
      parse_error(R"({"meshes": [{"triangles": [], "transform": {"scale": [1, 0, 1]}}]})");
  EXPECT_EQ(singular.location(), "meshes[0].transform");
  EXPECT_TRUE(Contains(singular.message(), "singular"));

  const SceneError projective = parse_error(R"({"meshes": [{"triangles": [],
    "transform": {"matrix": [1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0, 0, 0, 1, 0]}}]})");
  EXPECT_EQ(projective.location(), "meshes[0].transform.matrix");
  EXPECT_TRUE(Contains(projective.message(), "last row must be [0, 0, 0, 1]"));
}

TEST(SceneLoader, ExpandsIndexedFacesIntoPolygons) {
  const Scene scene = parse(R"({"meshes": [{"name": "roof", "color": [0.5, 0.5, 0.5],
    "vertices": [[0, 0, 0], [2, 0, 0], [2, 2, 0], [0, 2, 0], [1, 1, 1]],
    "faces": [[0, 1, 2, 3], [0, 1, 4]]}]})");
  ASSERT_EQ(scene.polygons.size(), 2u);
  const Polygon& square = scene.polygons[0];
  EXPECT_EQ(square.origin, "meshes[0].faces[0]");
  ASSERT_EQ(square.vertices.size(), 4u);
  EXPECT_EQ(square.vertices[2], glm::dvec3(2, 2, 0));
  const Polygon& side = scene.polygons[1];
  EXPECT_EQ(side.origin, "meshes[0].faces[1]");
  EXPECT_EQ(side.vertices[2], glm::dvec3(1, 1, 1));
  for (const Polygon& p : scene.polygons) {
    EXPECT_EQ(p.name, "roof");
    EXPECT_EQ(p.color, glm::vec3(0.5f));
  }
}

TEST(SceneLoader, RejectsFaceIndexOutOfRangeNamingTheFace) {
  const SceneError e = parse_error(R"({"meshes": [{
    "vertices": [[0, 0, 0], [1, 0, 0], [0, 1, 0], [1, 1, 0]],
    "faces": [[0, 1, 2], [1, 3, 4]]}]})");
  EXPECT_EQ(e.location(), "meshes[0].faces[1]");
  EXPECT_EQ(e.message(),
            "vertex index 4 is out of range: the mesh has 4 vertices, numbered from 0");
}

TEST(SceneLoader, RejectsMeshWithoutExactlyOneGeometrySource) {
  const SceneError none = parse_error(R"({"meshes": [{"name": "nothing"}]})");
  EXPECT_EQ(none.location(), "meshes[0]");
  EXPECT_TRUE(Contains(none.message(), "a mesh needs a geometry source"));

  const SceneError two = parse_error(R"({"meshes": [{"obj": "a.obj", "triangles": []}]})");
  EXPECT_EQ(two.location(), "meshes[0]");
  EXPECT_TRUE(Contains(two.message(), "exactly one geometry source"));

  const SceneError half = parse_error(R"({"meshes": [{"vertices": [[0, 0, 0]]}]})");
  EXPECT_EQ(half.location(), "meshes[0]");
  EXPECT_EQ(half.message(), "\"vertices\" needs \"faces\" that index them");
}

TEST(SceneLoader, ImportsObjFacesAsPolygonsKeepingQuads) {
  const TempDir dir;
  dir.write("tiny.obj", kQuadObj);
  const Scene scene = parse(R"({"meshes": [{"obj": "tiny.obj", "name": "tile",
    "transform": {"translate": [0, 0, -1]}}]})",
                            {}, dir.path());
  ASSERT_EQ(scene.polygons.size(), 2u);
  const Polygon& quad = scene.polygons[0];
  EXPECT_EQ(quad.origin, "meshes[0] (tiny.obj) face 1");
  EXPECT_EQ(quad.name, "tile");
  ASSERT_EQ(quad.vertices.size(), 4u);
  ExpectNear(quad.vertices[2], {1, 1, -1});
  ASSERT_EQ(quad.uvs.size(), 4u);
  EXPECT_EQ(quad.uvs[1], glm::dvec2(1, 0));
  ASSERT_EQ(quad.normals.size(), 4u);
  ExpectNear(quad.normals[0], {0, 0, 1});
  EXPECT_EQ(quad.color, default_polygon_color(1));

  const Polygon& triangle = scene.polygons[1];
  EXPECT_EQ(triangle.origin, "meshes[0] (tiny.obj) face 2");
  EXPECT_EQ(triangle.vertices.size(), 3u);
  EXPECT_TRUE(triangle.uvs.empty());
  EXPECT_TRUE(triangle.normals.empty());
}

TEST(SceneLoader, ReportsMissingObjFileAtItsKey) {
  const TempDir dir;
  const SceneError e = parse_error(R"({"meshes": [{"obj": "missing.obj"}]})", {}, dir.path());
  EXPECT_EQ(e.file(), kSource);
  EXPECT_EQ(e.location(), "meshes[0].obj");
  EXPECT_TRUE(Contains(e.message(), "missing.obj\" cannot be opened: No such file or directory"));
}

TEST(SceneLoader, RejectsObjIndexZeroNamingTheLine) {
  const TempDir dir;
  dir.write("zero.obj", "v 0 0 0\nv 1 0 0\nv 0 1 0\nf 0 1 2\n");
  const SceneError e = parse_error(R"({"meshes": [{"obj": "zero.obj"}]})", {}, dir.path());
  EXPECT_EQ(e.location(), "meshes[0].obj");
  EXPECT_TRUE(Contains(
      e.message(),
      "zero.obj\" line 4: face corner '0' has an index that is not a nonzero whole number"))
      << e.message();
}

// tinyobjloader would read these as an overflowed index and as zeros; the JSON loader refuses both.
TEST(SceneLoader, RejectsObjHugeIndexAndNonFiniteCoordinatesNamingTheLine) {
  const TempDir dir;
  dir.write("huge.obj", "v 0 0 0\nv 1 0 0\nv 0 1 0\n\nf 1 2 99999999999999999999\n");
  const SceneError huge = parse_error(R"({"meshes": [{"obj": "huge.obj"}]})", {}, dir.path());
  EXPECT_TRUE(Contains(huge.message(), "huge.obj\" line 5: face corner '99999999999999999999'"))
      << huge.message();
  dir.write("nan.obj", "v 0 0 0\nv nan inf 0\nv 0 1 0\nf 1 2 3\n");
  const SceneError nan = parse_error(R"({"meshes": [{"obj": "nan.obj"}]})", {}, dir.path());
  EXPECT_TRUE(Contains(nan.message(), "nan.obj\" line 2: 'nan' is not a finite number"))
      << nan.message();
  dir.write("normals.obj", "v 0 0 0\nv 1 0 0\nv 0 1 0\nvn 0 0 1e999\nf 1//1 2//1 3//1\n");
  const SceneError vn = parse_error(R"({"meshes": [{"obj": "normals.obj"}]})", {}, dir.path());
  EXPECT_TRUE(Contains(vn.message(), "line 4: '1e999' is not a finite number")) << vn.message();
  // The forms OBJ allows stay accepted: negative (relative) indices, v//vn, v/vt, + signs.
  dir.write("good.obj", "v +0 0 0\nv 1 0 0\nv 0 1 0\nvt 0 0\nvn 0 0 1\nf -3/1/1 -2//1 -1/1\n");
  EXPECT_NO_THROW(parse(R"({"meshes": [{"obj": "good.obj"}]})", {}, dir.path()));
}

TEST(SceneLoader, RejectsObjFaceIndexOutOfRangeNamingTheFace) {
  const TempDir dir;
  dir.write("short.obj", "v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 3\nf 1 2 9\n");
  const SceneError e = parse_error(R"({"meshes": [{"obj": "short.obj"}]})", {}, dir.path());
  EXPECT_EQ(e.location(), "meshes[0] (short.obj) face 2");
  EXPECT_EQ(e.message(), "refers to vertex 9, but the file has 3 (OBJ counts from 1)");
}

TEST(SceneLoader, RejectsObjFileLargerThanLimit) {
  const TempDir dir;
  dir.write("tiny.obj", kQuadObj);
  SceneLimits limits;
  limits.max_file_bytes = 16;
  const SceneError e = parse_error(R"({"meshes": [{"obj": "tiny.obj"}]})", limits, dir.path());
  EXPECT_EQ(e.location(), "meshes[0].obj");
  EXPECT_TRUE(Contains(e.message(), "bytes, over max_file_bytes = 16"));
}

// ---- Files -----------------------------------------------------------------------------------

TEST(SceneLoader, ReportsMissingSceneFileWithoutLocation) {
  const TempDir dir;
  const std::filesystem::path path = dir.path() / "absent.json";
  const SceneError e = load_error(path);
  EXPECT_EQ(e.file(), path.string());
  EXPECT_EQ(e.location(), "");
  EXPECT_EQ(std::string(e.what()),
            path.string() + ": the scene file cannot be opened: No such file or directory");
}

TEST(SceneLoader, RejectsSceneFileLargerThanLimitBeforeReadingIt) {
  const TempDir dir;
  const std::filesystem::path path = dir.write("big.json", "{\"description\": \"0123456789\"}");
  SceneLimits limits;
  limits.max_file_bytes = 10;
  const SceneError e = load_error(path, limits);
  EXPECT_EQ(e.location(), "");
  EXPECT_EQ(e.message(), "the scene file is 29 bytes, over max_file_bytes = 10");
}

TEST(SceneLoader, RejectsDirectoryAsSceneFile) {
  const TempDir dir;
  EXPECT_TRUE(Contains(load_error(dir.path()).message(), "is a directory"));
}

TEST(SceneLoader, LoadsSceneFileResolvingObjPathsAgainstItsDirectory) {
  const TempDir dir;
  dir.write("models/tiny.obj", kQuadObj);
  const std::filesystem::path path =
      dir.write("scene.json", R"({"meshes": [{"obj": "models/tiny.obj"}]})");
  const Scene scene = load_scene(path);
  EXPECT_EQ(scene.source, path.string());
  ASSERT_EQ(scene.polygons.size(), 2u);
  EXPECT_EQ(scene.polygons[0].origin, "meshes[0] (models/tiny.obj) face 1");
}

TEST(SceneLoader, ReadsMaterialsAndLightsThatWereOnceReserved) {
  const Scene scene = parse(
      R"({"materials": [{"name": "m"}], "lights": [{"position": [0, 5, 0]}], "polygons": []})");
  EXPECT_TRUE(scene.warnings.empty());
  ASSERT_EQ(scene.materials.size(), 1u);
  ASSERT_EQ(scene.lights.size(), 1u);
  EXPECT_EQ(scene.lights[0].kind, LightKind::point);
  EXPECT_TRUE(Contains(parse_error(R"({"materials": {}})").what(), "materials"));
}

TEST(SceneLoader, LoadsTheDocumentedExampleScenes) {
  const std::filesystem::path dir = std::filesystem::path(CGW_SOURCE_DIR) / "tests/data/scenes";
  const Scene minimal = load_scene(dir / "minimal.json");
  EXPECT_EQ(minimal.polygons.size(), 1u);
  EXPECT_TRUE(minimal.warnings.empty());

  const Scene full = load_scene(dir / "full.json");
  // 2 OBJ faces + 4 tetrahedron faces + 2 triangles, then 1 polygon.
  ASSERT_EQ(full.polygons.size(), 9u);
  EXPECT_EQ(full.polygons[0].origin, "meshes[0] (quad_and_triangle.obj) face 1");
  EXPECT_EQ(full.polygons[8].name, "sign");
  EXPECT_TRUE(full.warnings.empty());
  ASSERT_EQ(full.lights.size(), 1u);  // a point light (the default type)
  // The floor quad: unit square scaled by 4, turned -90 degrees about x, moved to centre it.
  ExpectNear(full.polygons[0].vertices[2], {2, 0, -2});
}

// ---- Robustness ------------------------------------------------------------------------------

constexpr std::string_view kEveryInlineKey = R"({
  "description": "d", "image": {"width": 8, "height": 8, "background": [0, 0, 0]},
  "camera": {"projection": "orthographic", "eye": [0, 0, 5], "target": [0, 0, 0],
             "up": [0, 1, 0], "fovy": 40, "height": 3, "near": 1, "far": 9},
  "polygons": [{"vertices": [[0, 0, 0], [1, 0, 0], [0, 1, 0]], "color": [1, 0, 0],
                "uvs": [[0, 0], [1, 0], [0, 1]], "name": "p"}],
  "meshes": [{"vertices": [[0, 0, 0], [1, 0, 0], [0, 1, 0]], "faces": [[0, 1, 2]],
              "transform": {"scale": [1, 2, 3], "rotate": [10, 20, 30]}},
             {"triangles": [[[0, 0, 0], [1, 0, 0], [0, 1, 0]]],
              "transform": {"matrix": [1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1]}}],
  "lights": []
})";

// Parsing must end in a Scene or a SceneError, never in a crash, a hang or another exception.
void ExpectSceneOrSceneError(const std::string& text) {
  try {
    parse(text);
  } catch (const SceneError&) {
  } catch (const std::exception& other) {
    ADD_FAILURE() << "unexpected " << other.what() << " for:\n" << text;
  }
}

TEST(SceneLoader, NeverFailsOtherThanWithSceneErrorOnTruncatedOrCorruptedScenes) {
  ASSERT_EQ(parse(kEveryInlineKey).polygons.size(), 3u);
  for (std::size_t length = 0; length < kEveryInlineKey.size(); ++length) {
    ExpectSceneOrSceneError(std::string(kEveryInlineKey.substr(0, length)));
  }
  constexpr int kMutations = 3000;
  // Structural characters, number parts, escapes, invalid UTF-8 and a NUL byte.
  const std::string kReplacements = std::string("{}[]\",:0-e.9 \\\x80\xff\n") + '\0';
  std::mt19937 random(20240601);  // fixed seed: the same inputs every run
  std::uniform_int_distribution<std::size_t> position(0, kEveryInlineKey.size() - 1);
  std::uniform_int_distribution<std::size_t> replacement(0, kReplacements.size() - 1);
  for (int i = 0; i < kMutations; ++i) {
    std::string text(kEveryInlineKey);
    text[position(random)] = kReplacements[replacement(random)];
    text[position(random)] = kReplacements[replacement(random)];
    ExpectSceneOrSceneError(text);
  }
}

}  // namespace
}  // namespace cgw
