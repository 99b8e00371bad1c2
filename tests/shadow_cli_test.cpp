// The shadow and transparency stages on the command line: their flags, their pictures (a light's
// depth maps, shadow errors, layers per pixel), their errors in the stats JSON, --vary over them,
// the shadow bench, and clear errors for what does not fit.
#include <gtest/gtest.h>

#include "workbench_runner.h"

namespace cgw::test {
namespace {

using ShadowCli = WorkbenchTest;

TEST_F(ShadowCli, RenderCastsShadowsDrawsTheDepthMapsAndCountsTheErrors) {
  const Outcome o =
      run_workbench("render --scene " + shipped_scene("shadow_cornell_box_30.json") +
                    " --shading phong --shadow shadow-zbuffer:resolution=256 --out " +
                    path("c.png") + " --shadow-map " + path("m.png") + " --shadow-error " +
                    path("e.png") + " --stats " + path("s.json"));
  ASSERT_EQ(o.exit_code, 0) << o.output;
  for (const char* f : {"c.png", "m.png", "e.png"})
    EXPECT_TRUE(std::filesystem::exists(dir_ / f)) << f;
  const nlohmann::json frame = read_json("s.json").at("frames").at(0);
  EXPECT_EQ(frame.at("recipe").at("shadow"), "shadow-zbuffer:resolution=256");
  EXPECT_EQ(frame.at("error").at("reference"), "zbuffer / exact / blinn / shadow-rays");
  EXPECT_GT(frame.at("error").at("shadow").at("acne_pixels").get<double>(), 1000.0) << "no bias";
  EXPECT_EQ(frame.at("counters").at("shadow/maps").get<double>(), 1.0) << "one sun";
}

TEST_F(ShadowCli, VaryShadowPutsEveryMethodBesideTheReference) {
  const Outcome o = run_workbench(
      "compare --scene " + shipped_scene("shadow_thin_wall.json") +
      " --shading phong --vary shadow=none,shadow-zbuffer:slope-bias=1,shadow-polygons --out " +
      path("cmp"));
  ASSERT_EQ(o.exit_code, 0) << o.output;
  EXPECT_TRUE(std::filesystem::exists(dir_ / "cmp" / "contact_sheet.png"));
  EXPECT_TRUE(std::filesystem::exists(dir_ / "cmp" / "shadow_error_none.png"));
  const nlohmann::json s = read_json("cmp/stats.json");
  ASSERT_EQ(s.at("frames").size(), 3u);
  EXPECT_GT(s.at("frames").at(0).at("error").at("shadow").at("leak_pixels").get<double>(), 1000.0)
      << "none";
  EXPECT_EQ(s.at("frames").at(2).at("error").at("shadow").at("leak_pixels").get<double>(), 0.0)
      << "polygons";
}

TEST_F(ShadowCli, TransparencyHasItsFlagItsHeatMapAndItsVariants) {
  const Outcome o =
      run_workbench("render --scene " + shipped_scene("transparency_glass_panes.json") +
                    " --shading phong --transparency filtered --out " + path("t.png") +
                    " --layers-heat " + path("l.png") + " --stats " + path("s.json"));
  ASSERT_EQ(o.exit_code, 0) << o.output;
  EXPECT_TRUE(std::filesystem::exists(dir_ / "l.png"));
  const nlohmann::json frame = read_json("s.json").at("frames").at(0);
  EXPECT_EQ(frame.at("counters").at("transparency/max_layers").get<double>(), 4.0)
      << "three panes and the wall";
  const Outcome v = run_workbench(
      "stats --scene " + shipped_scene("transparency_interpenetration.json") +
      " --shading phong --vary transparency=filtered:order=depth-sorted,filtered --json " +
      path("v.json"));
  ASSERT_EQ(v.exit_code, 0) << v.output;
  const nlohmann::json frames = read_json("v.json").at("frames");
  EXPECT_GT(frames.at(0).at("error").at("pixels_beyond_one_step").get<double>(), 100.0);
  EXPECT_EQ(frames.at(1).at("error").at("pixels_beyond_one_step").get<double>(), 0.0);
}

TEST_F(ShadowCli, TheShadowBenchWritesItsPlot) {
  const Outcome o = run_workbench("bench --family shadow --quick --scenes " +
                                  shipped_scene("shadow_pole.json") + " --out " + path("b"));
  ASSERT_EQ(o.exit_code, 0) << o.output;
  for (const char* f : {"bench.json", "bench.csv", "bench.svg"})
    EXPECT_TRUE(std::filesystem::exists(dir_ / "b" / f)) << f;
}

TEST_F(ShadowCli, WhatDoesNotFitIsAUsageError) {
  const std::string scene =
      " --scene " + shipped_scene("shadow_pole.json") + " --out " + path("x.png");
  for (const std::string& bad :
       {std::string(" --shadow shadow-zbuffer:pcf=2 --shading phong"),
        std::string(" --shadow sunlight --shading phong"),
        std::string(" --shadow-map ") + path("m.png") + " --shading phong",
        std::string(" --layers-heat ") + path("l.png"),
        std::string(" --shadow shadow-rays --shading phong:precision=float")}) {
    const Outcome o = run_workbench("render" + scene + bad);
    EXPECT_EQ(o.exit_code, 2) << bad << "\n" << o.output;
  }
}

}  // namespace
}  // namespace cgw::test
