// End to end: runs the built `workbench` and checks its files, its output and its exit codes.
#include <gtest/gtest.h>
#include <sys/wait.h>

#include <algorithm>
#include <array>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>

#include "common/vector_clones.h"
#include "io/image_io.h"
#include "measure/counter_descriptions.h"
#include "report/summary.h"
#include "workbench_runner.h"

namespace {

namespace fs = std::filesystem;

const std::string kWorkbench = CGW_WORKBENCH_EXE;
const fs::path kScenes = fs::path(CGW_SOURCE_DIR) / "scenes";

using cgw::test::Outcome;
Outcome run(const std::string& arguments) { return cgw::test::run_workbench(arguments); }

class WorkbenchCli : public cgw::test::WorkbenchTest {};

std::string scene(const std::string& name) { return "'" + (kScenes / name).string() + "'"; }

TEST_F(WorkbenchCli, ListNamesEveryVisibilityAlgorithm) {
  const Outcome o = run("list");
  EXPECT_EQ(o.exit_code, 0);
  EXPECT_NE(o.output.find("zbuffer"), std::string::npos);
  EXPECT_NE(o.output.find("raycast (reference)"), std::string::npos);
  const Outcome j = run("list --json");
  ASSERT_EQ(j.exit_code, 0);
  const auto doc = nlohmann::json::parse(j.output);
  EXPECT_EQ(doc["families"][0]["family"], "visibility");
  EXPECT_GE(doc["families"][0]["algorithms"].size(), 2u);
}

// list --json describes every counter of the core table, with who keeps it.
TEST_F(WorkbenchCli, ListJsonDescribesEveryCounter) {
  const Outcome j = run("list --json");
  ASSERT_EQ(j.exit_code, 0);
  const auto counters = nlohmann::json::parse(j.output).at("counters");
  ASSERT_EQ(counters.size(), cgw::counter_descriptions().size());
  bool found = false;
  for (const auto& c : counters) {
    EXPECT_FALSE(c.at("meaning").get<std::string>().empty()) << c;
    EXPECT_FALSE(c.at("unit").get<std::string>().empty()) << c;
    if (c.at("name") != "visibility/depth_tests") continue;
    found = true;
    EXPECT_EQ(c.at("kept_by")[0].at("family"), "visibility");
    EXPECT_EQ(c.at("kept_by")[0].at("algorithms")[0], "zbuffer");
  }
  EXPECT_TRUE(found);
}

TEST_F(WorkbenchCli, RenderWritesImageIdsDepthHeatAndStats) {
  const Outcome o =
      run("render --scene " + scene("default.json") + " --algo zbuffer --size 160x120 --out " +
          path("c.png") + " --ids " + path("ids.tif") + " --depth " + path("d.exr") + " --heat " +
          path("h.png") + " --stats " + path("s.json"));
  ASSERT_EQ(o.exit_code, 0) << o.output;
  const cgw::Image8 color = cgw::read_png(dir_ / "c.png");
  EXPECT_EQ(color.width, 160);
  EXPECT_EQ(color.height, 120);
  int w = 0, h = 0;
  const auto ids = cgw::read_uint32_image(dir_ / "ids.tif", w, h);
  EXPECT_EQ(w, 160);
  EXPECT_EQ(h, 120);
  EXPECT_GT(*std::max_element(ids.begin(), ids.end()), 8u) << "mesh faces have ids above 8";
  EXPECT_TRUE(fs::exists(dir_ / "d.exr"));
  EXPECT_TRUE(fs::exists(dir_ / "h.png"));
  const auto stats = read_json("s.json");
  EXPECT_EQ(stats["width"], 160);
  EXPECT_EQ(stats["results"][0]["algorithm"], "zbuffer");
  EXPECT_EQ(stats["results"][0]["error"]["reference"], "raycast");
  EXPECT_EQ(stats["results"][0]["error"]["pixels_differing"], 0);
}

TEST_F(WorkbenchCli, RenderTraceRecordsZBufferFragmentsInOrderUpToTheLimit) {
  const Outcome o = run("render --scene " + scene("diagonal_split.json") +
                        " --algo zbuffer --out " + path("c.png") + " --trace " + path("t.json"));
  ASSERT_EQ(o.exit_code, 0) << o.output;
  const auto t = read_json("t.json");
  EXPECT_EQ(t["algorithm"], "zbuffer");
  EXPECT_EQ(t["events_seen"], 25) << "one event per fragment";
  EXPECT_EQ(t["events"][0]["step"], "fragment");
  EXPECT_EQ(t["events"][0]["id"], 1);
  EXPECT_EQ(t["events"].back()["id"], 2) << "polygons are drawn in id order";
  const Outcome limited =
      run("render --scene " + scene("diagonal_split.json") + " --algo zbuffer --out " +
          path("c.png") + " --trace " + path("t2.json") + " --trace-limit 10");
  ASSERT_EQ(limited.exit_code, 0) << limited.output;
  const auto t2 = read_json("t2.json");
  EXPECT_EQ(t2["events"].size(), 10u);
  EXPECT_EQ(t2["events_seen"], 25);
  EXPECT_TRUE(t2["truncated"].get<bool>());
}

TEST_F(WorkbenchCli, StatsDumpsCountersTimesAndErrorsInTheDocumentedShape) {
  const Outcome o = run("stats --scene " + scene("concave.json") +
                        " --algo all --repeat 3 --json " + path("s.json"));
  ASSERT_EQ(o.exit_code, 0) << o.output;
  EXPECT_NE(o.output.find("px differing"), std::string::npos) << "prints the table";
  const auto s = read_json("s.json");
  EXPECT_TRUE(s["scene"].is_string());
  EXPECT_EQ(s["width"], 320);
  EXPECT_EQ(s["height"], 240);
  ASSERT_GE(s["results"].size(), 2u);
  for (const auto& r : s["results"]) {
    EXPECT_EQ(r["family"], "visibility");
    EXPECT_TRUE(r["options"].is_object());
    EXPECT_EQ(r["time_ms"]["repeat"], 3);
    EXPECT_LE(r["time_ms"]["min"].get<double>(), r["time_ms"]["median"].get<double>());
    EXPECT_LE(r["time_ms"]["median"].get<double>(), r["time_ms"]["max"].get<double>());
    EXPECT_TRUE(r["counters"].contains("visibility/pixels_covered"));
    EXPECT_EQ(r["error"]["pixels_differing"], 0);
    EXPECT_EQ(r["error"]["fraction"], 0.0);
  }
  const auto& results = s["results"];
  EXPECT_TRUE(std::any_of(results.begin(), results.end(), [](const auto& r) {
    return r["algorithm"] == "zbuffer" && r["counters"].contains("visibility/depth_tests");
  })) << "the z-buffer's own counters are dumped beside the shared ones";
}

TEST_F(WorkbenchCli, CompareWritesOnePngPerAlgorithmASheetDiffsAndStats) {
  const Outcome o = run("compare --scene " + scene("default.json") + " --out " + path("out"));
  ASSERT_EQ(o.exit_code, 0) << o.output;
  const auto listed = nlohmann::json::parse(run("list --json").output)["families"][0]["algorithms"];
  std::vector<std::string> algorithms;
  for (const auto& a : listed) algorithms.push_back(a["name"]);
  ASSERT_GE(algorithms.size(), 3u) << "raycast, zbuffer and the gl peer at least";
  for (const std::string& algo : algorithms) {
    EXPECT_TRUE(fs::exists(dir_ / "out" / (algo + ".png"))) << algo;
    EXPECT_TRUE(fs::exists(dir_ / "out" / ("diff_" + algo + ".png"))) << algo;
    EXPECT_TRUE(fs::exists(dir_ / "out" / ("complexity_" + algo + ".png"))) << algo;
  }
  const cgw::Image8 sheet = cgw::read_png(dir_ / "out" / "contact_sheet.png");
  // Side by side, wrapped into rows no wider than kMaxSheetWidth.
  const int n = static_cast<int>(algorithms.size());
  const int per_row = std::min(n, (cgw::kMaxSheetWidth - 10) / (480 + 10));
  const int rows = (n + per_row - 1) / per_row;
  EXPECT_GE(sheet.width, per_row * 480) << "images side by side";
  EXPECT_LE(sheet.width, cgw::kMaxSheetWidth);
  EXPECT_GT(sheet.height, rows * 3 * 360) << "image, heat map and difference, in every row";
  const auto stats = read_json("out/stats.json");
  ASSERT_EQ(stats["results"].size(), algorithms.size());
  for (const auto& r : stats["results"]) {
    EXPECT_EQ(r["error"]["pixels_differing"], 0) << r["algorithm"] << " on the default scene";
  }
}

TEST_F(WorkbenchCli, QuickBenchWritesJsonCsvAndSvgWithEveryAlgorithmOnEveryScene) {
  const Outcome o = run("bench --quick --scenes " + scene("concave.json") + " --out " + path("b"));
  ASSERT_EQ(o.exit_code, 0) << o.output;
  EXPECT_NE(o.output.find("zbuffer / llvmpipe fragment rate on soup-1000-dc10"), std::string::npos)
      << o.output;
  const auto b = read_json("b/bench.json");
  const auto listed = nlohmann::json::parse(run("list --json").output)["families"][0]["algorithms"];
  // One scene file plus 3 sizes x 2 depth-complexity series.
  EXPECT_EQ(b["rows"].size(), 7 * listed.size());
  for (const auto& r : b["rows"]) {
    ASSERT_TRUE(r["ran"].get<bool>()) << r.dump();
    EXPECT_GT(r["time_ms"]["median"].get<double>(), 0.0);
    if (r["algorithm"] != "gl") {
      EXPECT_EQ(r["error"]["pixels_differing"], 0) << r.dump();
    }
  }
  EXPECT_TRUE(fs::exists(dir_ / "b" / "bench.csv"));
  std::ifstream svg(dir_ / "b" / "bench.svg");
  const std::string text((std::istreambuf_iterator<char>(svg)), std::istreambuf_iterator<char>());
  EXPECT_NE(text.find("<svg"), std::string::npos);
  EXPECT_NE(text.find("polyline"), std::string::npos) << "the Pareto front is drawn";
}

TEST_F(WorkbenchCli, BenchSkipsRunsPredictedOverItsBudget) {
  const Outcome o =
      run("bench --quick --algo raycast,zbuffer --sizes 10,1000 --budget-ms 1 --scenes " +
          scene("diagonal_split.json") + " --out " + path("b"));
  ASSERT_EQ(o.exit_code, 0) << o.output;
  bool skipped = false;
  const auto bench = read_json("b/bench.json");  // a named object: rows must not dangle
  for (const auto& r : bench["rows"]) {
    skipped |= r["algorithm"] == "raycast" && !r["ran"].get<bool>();
  }
  EXPECT_TRUE(skipped) << o.output;
}

TEST_F(WorkbenchCli, BenchSaysWhyAnotherAlgorithmStandsInForTheReference) {
  // raycast not asked for: the stand-in says so, not "over budget".
  const Outcome o = run("bench --quick --algo zbuffer,painter --sizes 10,100 --scenes " +
                        scene("diagonal_split.json") + " --out " + path("b"));
  ASSERT_EQ(o.exit_code, 0) << o.output;
  EXPECT_NE(o.output.find("painter (exact; raycast not among --algo)"), std::string::npos)
      << o.output;
  EXPECT_EQ(o.output.find("over budget"), std::string::npos) << o.output;
  // No size of 1000 or more: no exponent, and the line says why instead of standing empty.
  EXPECT_NE(o.output.find("not fitted: it needs two sizes of 1000 or more"), std::string::npos)
      << o.output;
}

TEST_F(WorkbenchCli, UnknownAlgorithmExitsTwoAndListsTheValidOnes) {
  const Outcome o =
      run("render --scene " + scene("default.json") + " --algo zbufer --out " + path("x.png"));
  EXPECT_EQ(o.exit_code, 2);
  EXPECT_NE(o.output.find("unknown visibility algorithm 'zbufer'"), std::string::npos) << o.output;
  EXPECT_NE(o.output.find("raycast"), std::string::npos);
  EXPECT_FALSE(fs::exists(dir_ / "x.png"));
}

TEST_F(WorkbenchCli, BadSceneExitsTwoNamingTheFileAndPlace) {
  std::ofstream(dir_ / "bad.json") << "{\n  \"image\": {\"width\": 10,, }\n}\n";
  const Outcome o = run("stats --scene " + path("bad.json") + " --json " + path("s.json"));
  EXPECT_EQ(o.exit_code, 2);
  EXPECT_NE(o.output.find("bad.json"), std::string::npos) << o.output;
  EXPECT_NE(o.output.find("line 2"), std::string::npos) << o.output;
  const Outcome missing = run("stats --scene " + path("nope.json") + " --json " + path("s.json"));
  EXPECT_EQ(missing.exit_code, 2);
  EXPECT_NE(missing.output.find("nope.json"), std::string::npos) << missing.output;
}

TEST_F(WorkbenchCli, UsageErrorsExitTwoAndHelpExitsZero) {
  EXPECT_EQ(run("frobnicate").exit_code, 2);
  unsetenv("DISPLAY");  // with a display, `workbench` alone opens the window
  EXPECT_EQ(run("").exit_code, 2);
  EXPECT_EQ(run("stats --scene " + scene("default.json")).exit_code, 2) << "--json is required";
  EXPECT_EQ(
      run("stats --scene " + scene("default.json") + " --json " + path("s.json") + " --repeat 0")
          .exit_code,
      2);
  EXPECT_EQ(run("render --scene " + scene("default.json") + " --algo zbuffer --out " +
                path("c.png") + " --size 0x5")
                .exit_code,
            2);
  EXPECT_EQ(run("render --bogus 1").exit_code, 2);
  for (const std::string cmd : {"list", "render", "stats", "compare"}) {
    const Outcome o = run(cmd + " --help");
    EXPECT_EQ(o.exit_code, 0) << cmd;
    EXPECT_NE(o.output.find("usage: workbench " + cmd), std::string::npos) << cmd;
  }
}

TEST_F(WorkbenchCli, UnwritableOutputFailsWithoutCrashing) {
  const Outcome o = run("render --scene " + scene("diagonal_split.json") +
                        " --algo zbuffer --out /nonexistent-dir/c.png");
  EXPECT_EQ(o.exit_code, 1);
  EXPECT_NE(o.output.find("/nonexistent-dir/c.png"), std::string::npos) << o.output;
}

TEST_F(WorkbenchCli, TextureWritesImagesErrorsAndStatsPerFilter) {
  const Outcome o = run(
      "texture --scene " + scene("texture_checker_horizon.json") +
      " --filter trilinear,sat:precision=float32 --supersample 2 --repeat 1 --size 64x48 --out " +
      path("t"));
  ASSERT_EQ(o.exit_code, 0) << o.output;
  for (const char* f :
       {"truth.png", "trilinear.png", "error_trilinear.png", "fetches_trilinear.png",
        "lod_trilinear.png", "sat_precision-float32.png", "contact_sheet.png"}) {
    EXPECT_TRUE(fs::exists(dir_ / "t" / f)) << f;
  }
  std::ifstream in(dir_ / "t" / "stats.json");
  const nlohmann::json doc = nlohmann::json::parse(in);
  ASSERT_EQ(doc["filters"].size(), 2u);
  EXPECT_EQ(doc["filters"][0]["filter"], "trilinear");
  EXPECT_GT(doc["filters"][0]["counters"]["texture/texel_fetches"].get<double>(), 0.0);
  EXPECT_GT(doc["filters"][0]["error"]["rmse"].get<double>(), 0.0);
  EXPECT_EQ(doc["filters"][1]["options"]["precision"], "float32");
}

TEST_F(WorkbenchCli, TextureRefusesBadFiltersAndLimits) {
  const std::string base =
      "texture --scene " + scene("texture_zone_plate.json") + " --out " + path("t");
  Outcome o = run(base + " --filter bicubic");
  EXPECT_EQ(o.exit_code, 2);
  EXPECT_NE(o.output.find("valid: nearest, bilinear"), std::string::npos) << o.output;
  EXPECT_EQ(run(base + " --supersample 65").exit_code, 2);
  EXPECT_EQ(run(base + " --filter aniso:max-aniso=1000").exit_code, 2);
  o = run("list --json");
  EXPECT_NE(o.output.find("\"family\": \"texture\""), std::string::npos);
}

TEST_F(WorkbenchCli, BenchTextureFamilyWritesTheSpeedErrorFiles) {
  const Outcome o =
      run("bench --family texture --quick --algo bilinear,trilinear --size 48x36 --scenes " +
          scene("texture_checker_horizon.json") + " --out " + path("b"));
  ASSERT_EQ(o.exit_code, 0) << o.output;
  for (const char* f : {"bench.json", "bench.csv", "bench.svg"})
    EXPECT_TRUE(fs::exists(dir_ / "b" / f)) << f;
  EXPECT_NE(o.output.find("trilinear"), std::string::npos);
}

TEST_F(WorkbenchCli, BenchTextureScaleQuickTimesEveryFilterBesideBothPeersAndReportsTheTargets) {
  const Outcome o =
      run("bench --family texture --scale --quick --repeat 2 --gl-aniso-stride 8 --scenes " +
          scene("bench/texture_scale.json") + " --out " + path("s"));
  ASSERT_EQ(o.exit_code, 0) << o.output;
  const nlohmann::json doc = read_json("s/scale.json");
  EXPECT_EQ(doc["width"], 128);
  EXPECT_EQ(doc["texture"][0], 256);
  ASSERT_EQ(doc["rows"].size(), 10u);  // every registered filter
  for (const auto& row : doc["rows"]) {
    const std::string filter = row["filter"];
    EXPECT_GT(row["ours"]["samples_per_s"].get<double>(), 0.0) << filter;
    EXPECT_TRUE(row["oiio"]["ran"].get<bool>()) << filter;
    EXPECT_GT(row["oiio"]["rmse"].get<double>(), 0.0) << filter;
    const bool gl = filter != "ripmap" && filter != "sat" && filter != "ewa";
    EXPECT_EQ(row["llvmpipe"]["ran"].get<bool>(), gl) << filter;
    // Two rounds, each with a timed frame of every renderer that ran.
    EXPECT_EQ(row["ours"]["frame_ms"].size(), 2u) << filter;
    EXPECT_EQ(row["oiio"]["frame_ms"].size(), 2u) << filter;
    if (gl) {
      EXPECT_EQ(row["llvmpipe"]["frame_ms"].size(), 2u) << filter;
    }
    if (filter == "aniso") {
      EXPECT_NE(row["llvmpipe"]["note"].get<std::string>().find("one row in 8 (12 of 96 rows"),
                std::string::npos);
      EXPECT_TRUE(row.contains("ours_rmse_on_llvmpipe_rows"));
    }
  }
  ASSERT_EQ(doc["targets"].size(), 3u);
  for (const auto& t : doc["targets"]) EXPECT_FALSE(t["met"].is_null()) << t["target"];
  EXPECT_NE(o.output.find("target: trilinear >= llvmpipe's trilinear rate: "), std::string::npos)
      << o.output;
  EXPECT_NE(o.output.find("x (per round "), std::string::npos) << o.output;
  EXPECT_TRUE(fs::exists(dir_ / "s" / "scale.csv"));
  EXPECT_FALSE(fs::exists(dir_ / "s" / "oiio_textures"));  // OIIO's temporary files are gone
  EXPECT_EQ(doc["ours_lanes"], cgw::cpu_has_wide_lanes() ? 8 : 4);
}

TEST_F(WorkbenchCli, BenchTextureScaleTakesFourLanesWhenAskedAndSaysSo) {
  const Outcome o =
      run("bench --family texture --scale --quick --lanes 4 --algo nearest --scenes " +
          scene("bench/texture_scale.json") + " --out " + path("s4"));
  ASSERT_EQ(o.exit_code, 0) << o.output;
  EXPECT_EQ(read_json("s4/scale.json")["ours_lanes"], 4);
  EXPECT_NE(o.output.find("ours 4 lanes"), std::string::npos) << o.output;
}

TEST_F(WorkbenchCli, BenchTextureScaleRefusesBadInput) {
  const std::string base = "bench --family texture --scale --quick --out " + path("s");
  Outcome o = run(base + " --scenes a.json,b.json");
  EXPECT_EQ(o.exit_code, 2);
  EXPECT_NE(o.output.find("one scene"), std::string::npos) << o.output;
  EXPECT_EQ(run(base + " --scenes /nonexistent/scale.json").exit_code, 2);
  EXPECT_EQ(run(base + " --threads 0").exit_code, 2);
  EXPECT_EQ(run(base + " --algo scene").exit_code, 2);
  o = run(base + " --lanes 5");
  EXPECT_EQ(o.exit_code, 2);
  EXPECT_NE(o.output.find("--lanes: 4 or 8, not 5"), std::string::npos) << o.output;
  o = run("bench --family texture --threads 2 --out " + path("s"));
  EXPECT_EQ(o.exit_code, 2);
  EXPECT_NE(o.output.find("--threads belongs to --family texture --scale"), std::string::npos)
      << o.output;
}

}  // namespace
