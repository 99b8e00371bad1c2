// Bad input and explicit limits, end to end: each case ends quickly with exit 2 and a message
// that names the input, and the user's files are never overwritten.
#include <gtest/gtest.h>
#include <sys/stat.h>

#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>
#include <string>
#include <vector>

#include "workbench_runner.h"

namespace {

namespace fs = std::filesystem;
using cgw::test::Outcome;
using cgw::test::run_workbench;
using cgw::test::shipped_scene;

std::string read_bytes(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

std::string quoted(const fs::path& p) { return "'" + p.string() + "'"; }

class BadInput : public cgw::test::WorkbenchTest {
 protected:
  // A copy of a shipped scene in the test's folder, as a user's own file.
  fs::path own_scene(const std::string& shipped, const std::string& name) {
    const fs::path p = dir_ / name;
    fs::copy_file(fs::path(CGW_SOURCE_DIR) / "scenes" / shipped, p,
                  fs::copy_options::overwrite_existing);
    return p;
  }
  // The scene with its first texture replaced by `texture` (JSON).
  fs::path textured_scene(const std::string& name, const nlohmann::json& texture) {
    std::ifstream in(fs::path(CGW_SOURCE_DIR) / "scenes" / "texture_checker_horizon.json");
    nlohmann::json s = nlohmann::json::parse(in);
    nlohmann::json t = texture;
    t["name"] = s["textures"][0]["name"];
    s["textures"][0] = t;
    const fs::path p = dir_ / name;
    std::ofstream(p) << s.dump();
    return p;
  }
};

// Issue B: every output path that names an input is refused before anything is written.
TEST_F(BadInput, NoCommandOverwritesItsInputs) {
  const fs::path scene = own_scene("diagonal_split.json", "s.json");
  const std::string before = read_bytes(scene);
  fs::create_directories(dir_ / "sub");
  fs::create_symlink(scene, dir_ / "link.json");
  const std::string same_ways[] = {quoted(scene), quoted(dir_ / "sub" / ".." / "s.json"),
                                   quoted(dir_ / "link.json")};
  const std::string s = quoted(scene);
  std::vector<std::string> commands;
  for (const std::string& out : same_ways) {
    commands.push_back("stats --scene " + s + " --json " + out);
    commands.push_back("render --scene " + s + " --out " + out);
  }
  for (const std::string flag : {"stats", "trace", "heat", "ids", "depth", "error-heat"}) {
    commands.push_back("render --scene " + s + " --out " + path("ok.png") + " --" + flag + " " + s);
  }
  commands.push_back("pvs --scene " + s + " --json " + s);
  commands.push_back("screenshot --scene " + s + " --out " + s + " --size 320x200 --frames 1");
  for (const std::string& c : commands) {
    const Outcome o = run_workbench(c);
    EXPECT_EQ(o.exit_code, 2) << c << "\n" << o.output;
    EXPECT_NE(o.output.find("is an input of this command"), std::string::npos) << c << "\n"
                                                                               << o.output;
    ASSERT_EQ(read_bytes(scene), before) << "the scene was overwritten by: " << c;
  }
  EXPECT_FALSE(fs::exists(dir_ / "ok.png")) << "refused before anything is written";
}

TEST_F(BadInput, OutputFoldersDoNotOverwriteAnInputOfTheSameName) {
  // compare and texture write stats.json into --out DIR: a scene of that name there survives.
  fs::create_directories(dir_ / "out");
  const fs::path scene = own_scene("diagonal_split.json", "out/stats.json");
  const std::string before = read_bytes(scene);
  const Outcome o = run_workbench("compare --scene " + quoted(scene) + " --out " + path("out") +
                                  " --algo zbuffer,painter");
  EXPECT_EQ(o.exit_code, 2) << o.output;
  EXPECT_NE(o.output.find("stats.json is an input"), std::string::npos) << o.output;
  EXPECT_EQ(read_bytes(scene), before);
  const fs::path textured = own_scene("texture_checker_roll45.json", "out/truth.png");
  const std::string textured_before = read_bytes(textured);
  const Outcome t = run_workbench("texture --scene " + quoted(textured) + " --out " + path("out") +
                                  " --filter nearest --repeat 1 --supersample 1");
  EXPECT_EQ(t.exit_code, 2) << t.output;
  EXPECT_EQ(read_bytes(textured), textured_before);
}

// Issue 1: a FIFO or a device as a texture file would hang the image reader.
TEST_F(BadInput, SpecialFilesAsTexturesAreRefusedAtOnce) {
  ASSERT_EQ(mkfifo((dir_ / "fifo.png").c_str(), 0600), 0);
  for (const std::string& file : {(dir_ / "fifo.png").string(), std::string("/dev/zero")}) {
    const fs::path scene = textured_scene("fifo.json", {{"file", file}});
    const Outcome o = run_workbench("texture --scene " + quoted(scene) + " --out " + path("o"));
    EXPECT_EQ(o.exit_code, 2) << file << "\n" << o.output;
    EXPECT_NE(o.output.find("fifo.json: textures[0].file: texture file \"" + file +
                            "\" is not a regular file"),
              std::string::npos)
        << o.output;
  }
}

// Issue 2: the texel budget is checked when the scene loads, before a texel is allocated: under a
// 1 GiB address-space limit, a 16384^2 texture (4 GiB of texels) is exit 2 with the bytes it
// would need, not an allocation failure.
TEST_F(BadInput, TexturesOverTheTexelBudgetAreRefusedBeforeAllocating) {
  const fs::path scene =
      textured_scene("big.json", {{"procedural", "checker"}, {"size", {16384, 16384}}});
  const Outcome o = cgw::test::run_shell(
      cgw::test::address_space_limit(1048576) + "'" + std::string(CGW_WORKBENCH_EXE) +
      "' render --scene " + quoted(scene) + " --out " + path("o.png") + " --filter trilinear");
  EXPECT_EQ(o.exit_code, 2) << o.output;
  EXPECT_NE(
      o.output.find("big.json: textures: the 1 texture(s) hold 268435456 texels, over the budget "
                    "max_texels = "
                    "16777216; they would need 4096 MiB as RGBA floats, 5462 MiB with mipmaps"),
      std::string::npos)
      << o.output;
  EXPECT_NE(o.output.find("--max-texels"), std::string::npos) << o.output;
  // The flag moves the budget both ways: a 256^2 texture over a budget of 1000 texels.
  const fs::path small = own_scene("texture_checker_roll45.json", "small.json");
  const Outcome low = run_workbench("render --scene " + quoted(small) + " --out " + path("o.png") +
                                    " --max-texels 1000");
  EXPECT_EQ(low.exit_code, 2) << low.output;
  EXPECT_NE(low.output.find("over the budget max_texels = 1000"), std::string::npos) << low.output;
  EXPECT_EQ(run_workbench("render --scene " + quoted(small) + " --out " + path("o.png") +
                          " --max-texels 1e6")
                .exit_code,
            0);
}

// Issue 3: uv coordinates far outside [0, 1] run in bounded time and memory with every filter.
TEST_F(BadInput, HugeUvCoordinatesRunInBoundedTime) {
  std::ifstream in(fs::path(CGW_SOURCE_DIR) / "scenes" / "texture_checker_horizon.json");
  nlohmann::json s = nlohmann::json::parse(in);
  s["image"]["width"] = 96;
  s["image"]["height"] = 72;
  for (const double uv : {1e9, -1e12}) {
    s["polygons"][0]["uvs"][0] = {uv, uv};
    const fs::path scene = dir_ / "huge_uv.json";
    std::ofstream(scene) << s.dump();
    const Outcome o =
        cgw::test::run_shell(cgw::test::address_space_limit(4194304) + "timeout 120 '" +
                             std::string(CGW_WORKBENCH_EXE) + "' texture --scene " + quoted(scene) +
                             " --out " + path("o") + " --repeat 1 --supersample 2");
    EXPECT_EQ(o.exit_code, 0) << uv << "\n" << o.output;
  }
}

// Issue 4: every numeric flag is read by one parser with one set of rules.
TEST_F(BadInput, NumericFlagsRefuseWhatIsNotAPlainNumberInRange) {
  const std::string scene = shipped_scene("diagonal_split.json");
  const std::string out = path("o");
  const std::vector<std::pair<std::string, std::string>> cases = {
      {"bench --out " + out + " --sizes nan",
       "--sizes item nan: expected a whole number in [1, 2000000]"},
      {"bench --out " + out + " --sizes NaN", "--sizes item NaN"},
      {"bench --out " + out + " --sizes -nan", "--sizes item -nan"},
      {"bench --out " + out + " --sizes 1e7x", "--sizes item 1e7x"},
      {"bench --out " + out + " --sizes 1e7",
       "--sizes item 1e7: expected a whole number in [1, 2000000]"},
      {"bench --out " + out + " --size 99999x99999",
       "--size width 99999: expected a whole number in [1, 8192]"},
      {"bench --out " + out + " --size -1x5", "--size width -1"},
      {"bench --out " + out + " --size 0x0", "--size width 0"},
      {"bench --out " + out + " --family texture --scale --size 0x0 --scenes " +
           shipped_scene("bench/texture_scale.json"),
       "--size width 0"},
      {"bench --out " + out + " --budget-ms inf", "--budget-ms inf: expected a number"},
      {"stats --scene " + scene + " --json " + path("s.json") + " --algo ''",
       "--algo needs a value, got an empty one"},
      {"stats --scene " + scene + " --json " + path("s.json") + " --repeat 0x10",
       "--repeat 0x10: expected a whole number"},
      {"render --scene " + scene + " --out " + path("o.png") + " --size 10x10x10",
       "--size height 10x10"},
      {"render --scene " + scene + " --out " + path("o.png") + " --repeat ' 3'", "--repeat  3"},
      {"render --scene " + scene + " --out " + path("o.png") + " --threads 0x2",
       "--threads 0x2: not a valid value"},
      {"render --scene " + scene + " --out " + path("o.png") +
           " --algo painter --painter-max-splits 0x10",
       "--painter-max-splits 0x10"},
      {"pick --scene " + scene + " --pixel 0x1,2", "--pixel X 0x1"},
      {"texture --scene " + scene + " --out " + out + " --supersample 1e1", "--supersample 1e1"},
      {"screenshot --scene " + scene + " --out " + path("g.png") + " --probe 5xnan",
       "--probe Y nan"},
      {"colour --out " + out + " --levels 8.5", "--levels 8.5"},
  };
  for (const auto& [command, message] : cases) {
    const Outcome o = run_workbench(command);
    EXPECT_EQ(o.exit_code, 2) << command << "\n" << o.output;
    EXPECT_NE(o.output.find(message), std::string::npos) << command << "\n" << o.output;
  }
}

// Issue 5: a usage error is exit 2, whatever stage finds it.
TEST_F(BadInput, ACullTheSceneCannotHaveIsAUsageError) {
  const Outcome o = run_workbench("render --scene " + shipped_scene("default.json") +
                                  " --cull region-pvs --out " + path("o.png"));
  EXPECT_EQ(o.exit_code, 2) << o.output;
  EXPECT_NE(o.output.find("cull=region-pvs needs a scene divided into cells"), std::string::npos)
      << o.output;
}

// Issues 6 and 7: the long-running algorithms say how far they have got (every few seconds on a
// terminal; CGW_PROGRESS_MS=0 makes a line of every report).
TEST_F(BadInput, LongRunsReportTheirProgress) {
  const std::string exe =
      "CGW_PROGRESS_MS=0 '" + std::string(CGW_WORKBENCH_EXE) + "' render --out " + path("o.png");
  const Outcome painter = cgw::test::run_shell(
      exe + " --scene " + shipped_scene("painter_cycle.json") + " --algo painter");
  EXPECT_EQ(painter.exit_code, 0) << painter.output;
  EXPECT_NE(painter.output.find("pieces drawn, "), std::string::npos) << painter.output;
  EXPECT_NE(painter.output.find("--painter-max-splits"), std::string::npos) << painter.output;
  const Outcome raycast =
      cgw::test::run_shell(exe + " --scene " + shipped_scene("default.json") + " --algo raycast");
  EXPECT_EQ(raycast.exit_code, 0) << raycast.output;
  EXPECT_NE(raycast.output.find("raycast: row 100 of 360 after "), std::string::npos)
      << raycast.output;
  EXPECT_NE(raycast.output.find("raycast-kdtree casts the same rays through a tree"),
            std::string::npos);
  EXPECT_EQ(
      cgw::test::run_shell("CGW_PROGRESS_MS=0x1 '" + std::string(CGW_WORKBENCH_EXE) + "' list")
          .exit_code,
      2);
}

}  // namespace
