// Textured meshes: each geometry source (OBJ vt, indexed "uvs" per vertex, "triangles" with "uvs"
// per corner) names a texture, filter and combine function for all its faces; bad input is
// named by file and place; and a textured mesh renders exactly as the same faces written as
// lone polygons.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <random>

#include "scene/scene_loader.h"
#include "texture/texture_experiment.h"

namespace cgw {
namespace {

const std::filesystem::path kSource = CGW_SOURCE_DIR;
constexpr const char* kTextures = R"("textures": [{"name": "c", "procedural": "checker"}])";
constexpr const char* kSquare =
    R"("vertices": [[0,0,0],[1,0,0],[1,1,0],[0,1,0]], "faces": [[0,1,2,3]])";

// A directory of its own for the OBJ files of one test, removed afterwards.
class ObjDir {
 public:
  ObjDir()
      : path_(std::filesystem::temp_directory_path() /
              ("cgw_texture_mesh_" + std::to_string(std::random_device{}()))) {
    std::filesystem::create_directories(path_);
  }
  ~ObjDir() {
    std::error_code ignored;
    std::filesystem::remove_all(path_, ignored);
  }
  ObjDir(const ObjDir&) = delete;
  ObjDir& operator=(const ObjDir&) = delete;
  void write(const std::string& name, const std::string& text) const {
    std::ofstream(path_ / name) << text;
  }
  const std::filesystem::path& path() const { return path_; }

 private:
  std::filesystem::path path_;
};

Scene parse(const std::string& json,
            const std::filesystem::path& dir = std::filesystem::temp_directory_path()) {
  return parse_scene(json, "m.json", dir);
}

std::string error_of(const std::string& json,
                     const std::filesystem::path& dir = std::filesystem::temp_directory_path()) {
  try {
    parse(json, dir);
    return "";
  } catch (const SceneError& e) {
    return e.what();
  }
}

TEST(TextureMesh, EveryGeometrySourceCarriesItsTextureToEveryFace) {
  const ObjDir dir;
  dir.write("q.obj",
            "v 0 0 0\nv 1 0 0\nv 1 1 0\nv 0 1 0\nvt 0 0\nvt 2 0\nvt 2 3\nvt 0 3\nf 1/1 2/2 3/3 "
            "4/4\nf 1/1 3/3 4/4\n");
  const Scene s = parse(std::string("{") + kTextures + R"(, "meshes": [
      {"obj": "q.obj", "texture": "c", "filter": "ewa", "combine": "modulate"},
      {)" + kSquare + R"(, "uvs": [[0,0],[1,0],[1,1],[0,1]], "texture": "c"},
      {"triangles": [[[0,0,0],[1,0,0],[1,1,0]]], "uvs": [[[0.5,0],[1,0],[1,1]]], "texture": "c", "combine": "decal"}]})",
                        dir.path());
  ASSERT_EQ(s.polygons.size(), 4u);
  for (const Polygon& p : s.polygons) {
    EXPECT_EQ(p.texture, 0) << p.origin;
    EXPECT_EQ(p.uvs.size(), p.vertices.size()) << p.origin;
  }
  EXPECT_EQ(s.polygons[0].texture_filter, "ewa");
  EXPECT_EQ(s.polygons[1].texture_combine, TextureCombine::modulate);
  EXPECT_EQ(s.polygons[1].uvs[1], glm::dvec2(2, 3));  // OBJ face 2's second corner is vt 3
  EXPECT_EQ(s.polygons[1].texture_origin, "meshes[0]");
  EXPECT_EQ(s.polygons[2].texture_filter, "");  // the caller's choice, trilinear by default
  EXPECT_EQ(s.polygons[2].texture_combine, TextureCombine::replace);
  EXPECT_EQ(s.polygons[2].uvs[1], glm::dvec2(1, 0));
  EXPECT_EQ(s.polygons[3].uvs[0], glm::dvec2(0.5, 0));
  EXPECT_EQ(s.polygons[3].texture_combine, TextureCombine::decal);
}

TEST(TextureMesh, BadInputIsNamedByFileAndPlace) {
  const std::string head = std::string("{") + kTextures + R"(, "meshes": [{)";
  EXPECT_EQ(error_of(head + kSquare + R"(, "uvs": [[0,0],[1,0],[1,1]], "texture": "c"}]})"),
            "m.json: meshes[0].uvs: has 3 entries, but the mesh has 4 vertices; give one [u, v] "
            "per vertex");
  EXPECT_EQ(
      error_of(head + R"("triangles": [[[0,0,0],[1,0,0],[1,1,0]]], "uvs": [], "texture": "c"}]})"),
      "m.json: meshes[0].uvs: has 0 entries, but the mesh has 1 triangle; give one [[u, v], [u, "
      "v], [u, v]] "
      "per triangle");
  EXPECT_EQ(
      error_of(
          head +
          R"("triangles": [[[0,0,0],[1,0,0],[1,1,0]]], "uvs": [[[0,0],[1,0]]], "texture": "c"}]})"),
      "m.json: meshes[0].uvs[0]: expected the texture coordinates of the triangle's 3 corners, "
      "[[u, v], [u, v], [u, v]], got an array of 2 elements");
  EXPECT_EQ(
      error_of(head + kSquare + R"(, "uvs": [[0,0],[1,0],[1,1],[0,1]], "texture": "wood"}]})"),
      "m.json: meshes[0].texture: no texture named \"wood\" in \"textures\"; defined: c");
  EXPECT_EQ(error_of(head + kSquare + R"(, "uvs": [[0,0],[1,0],[1,1],[0,1]]}]})"),
            "m.json: meshes[0].uvs: texture coordinates need a \"texture\" to apply them to");
  EXPECT_EQ(error_of(head + kSquare + R"(, "texture": "c"}]})"),
            "m.json: meshes[0]: is textured but has no \"uvs\"; give one [u, v] per vertex");
  EXPECT_EQ(error_of(head + kSquare + R"(, "filter": "ewa"}]})"),
            "m.json: meshes[0]: \"filter\" and \"combine\" need a \"texture\"");
  EXPECT_EQ(error_of(head + kSquare +
                     R"(, "uvs": [[0,0],[1,0],[1,1],[0,1]], "texture": "c", "combine": "add"}]})"),
            "m.json: meshes[0].combine: unknown combine function \"add\"; valid: replace, decal, "
            "modulate");
  EXPECT_EQ(error_of(head + kSquare + R"(, "uvs": [[0,0],[1,0],[1,1],[0,"v"]], "texture": "c"}]})"),
            "m.json: meshes[0].uvs[3][1]: expected a number, got a string");

  const ObjDir dir;
  dir.write("half.obj", "v 0 0 0\nv 1 0 0\nv 1 1 0\nvt 0 0\nf 1/1 2/1 3/1\nf 1/1 2 3\n");
  EXPECT_EQ(error_of(head + R"("obj": "half.obj", "texture": "c"}]})", dir.path()),
            "m.json: meshes[0] (half.obj) face 2: is textured (meshes[0].texture) but not every "
            "corner has a "
            "texture coordinate; write its corners as v/vt or v/vt/vn");
  EXPECT_EQ(error_of(head + R"("obj": "half.obj", "uvs": [], "texture": "c"}]})", dir.path()),
            "m.json: meshes[0].uvs: an OBJ mesh takes its texture coordinates from the file's vt "
            "lines; \"uvs\" "
            "is for \"triangles\" and \"vertices\" meshes");
  // Without a texture an OBJ's vt are still imported, as before: no error.
  EXPECT_EQ(error_of(head + R"("obj": "half.obj"}]})", dir.path()), "");
}

TEST(TextureMesh, AnUnknownFilterOnAMeshIsNamedAtTheMesh) {
  const Scene s = parse(
      std::string("{") + kTextures + R"(, "camera": {"eye": [0.5, 0.5, 3], "target": [0.5, 0.5, 0]},
      "meshes": [{)" +
      kSquare + R"(, "uvs": [[0,0],[1,0],[1,1],[0,1]], "texture": "c", "filter": "cubic"}]})");
  try {
    run_texture_experiment(s, parse_texture_choices("scene"), 1, 1);
    ADD_FAILURE() << "expected a SceneError";
  } catch (const SceneError& e) {
    EXPECT_EQ(e.location(), "meshes[0].filter");
  }
}

TEST(TextureMesh, RendersAsTheSameFacesWrittenAsLonePolygons) {
  const Scene meshes = load_scene(kSource / "scenes/texture_mesh.json");
  const Scene polygons = load_scene(kSource / "tests/data/scenes/texture_mesh_as_polygons.json");
  ASSERT_EQ(meshes.polygons.size(), polygons.polygons.size());
  const auto choices = parse_texture_choices("scene,trilinear,ewa");
  const TextureExperiment a = run_texture_experiment(meshes, choices, 4, 1);
  const TextureExperiment b = run_texture_experiment(polygons, choices, 4, 1);
  ASSERT_EQ(a.visible.ids, b.visible.ids);
  // Every mesh shows textured: the crate (faces 1-6), the floor (7-10) and the sign (11-12).
  std::size_t textured_of[3] = {0, 0, 0};
  for (std::size_t k = 0; k < a.visible.ids.size(); ++k) {
    const PolygonId id = a.visible.ids[k];
    if (id != kBackgroundId && a.truth.textured[k]) ++textured_of[id <= 6 ? 0 : id <= 10 ? 1 : 2];
  }
  for (std::size_t m = 0; m < 3; ++m) EXPECT_GT(textured_of[m], 1000u) << "mesh " << m;
  EXPECT_EQ(a.truth.color, b.truth.color);
  ASSERT_EQ(a.results.size(), b.results.size());
  for (std::size_t r = 0; r < a.results.size(); ++r) {
    EXPECT_EQ(a.results[r].frame.color, b.results[r].frame.color) << a.results[r].choice.label;
    EXPECT_EQ(a.results[r].frame.textured, b.results[r].frame.textured)
        << a.results[r].choice.label;
  }
  // The scene choice uses each mesh's own filter: aniso, trilinear and ewa read more than trilinear
  // alone.
  EXPECT_GT(a.results[0].frame.counters.get("texture/texel_fetches"),
            a.results[1].frame.counters.get("texture/texel_fetches"));
}

}  // namespace
}  // namespace cgw
