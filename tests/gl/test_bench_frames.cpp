// `bench frames` at a tiny size, in both binaries that carry it: the JSON
// has exactly the shape issue 15 gives (other tools read it), every scene
// its size and samples, and each ratio is ours / floor, finite and
// positive. No time is checked, only that there is one. The command also
// fails by itself when the floor's picture differs from ours.
#include <gtest/gtest.h>

#include <unistd.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <set>
#include <string>

#include <nlohmann/json.hpp>

#include "gl_fixture.h"
#include "run_program.h"

namespace {

namespace fs = std::filesystem;

std::set<std::string> keys(const nlohmann::json& object) {
  std::set<std::string> k;
  for (const auto& [key, value] : object.items()) k.insert(key);
  return k;
}

void expectQuickReport(const nlohmann::json& report) {
  ASSERT_TRUE(report.is_object()) << report.dump();
  EXPECT_EQ(keys(report), (std::set<std::string>{"gl", "scenes", "ide", "ide_viewports", "objects_one_by_one"}));
  // The watchdog's syncs: three objects of the first scene, timed both ways.
  const auto& objects = report.at("objects_one_by_one");
  ASSERT_TRUE(objects.is_object()) << report.dump();
  EXPECT_EQ(objects.at("name").get<std::string>(), "plane256-phong-64x36-msaa4");
  EXPECT_GT(objects.at("together_ms").get<double>(), 0.0) << objects.dump();
  EXPECT_GT(objects.at("one_by_one_ms").get<double>(), 0.0) << objects.dump();
  EXPECT_DOUBLE_EQ(objects.at("ratio").get<double>(),
                   objects.at("one_by_one_ms").get<double>() / objects.at("together_ms").get<double>());
  EXPECT_EQ(keys(report.at("gl")), (std::set<std::string>{"renderer", "version"}));
  EXPECT_FALSE(report.at("gl").at("renderer").get<std::string>().empty());
  // Both binaries carry the IDE, so both measure it: --quick, the
  // renderer's default viewport quality only.
  const auto& ide = report.at("ide");
  ASSERT_TRUE(ide.is_object()) << report.dump();
  EXPECT_EQ(keys(ide), (std::set<std::string>{"ours_ms", "scene_only_ms", "ratio"}));
  const double ideOurs = ide.at("ours_ms").get<double>(), sceneOnly = ide.at("scene_only_ms").get<double>();
  EXPECT_GT(sceneOnly, 0.0) << ide.dump();
  // The IDE's frame draws that same scene and the panels besides.
  EXPECT_GT(ideOurs, 0.0) << ide.dump();
  EXPECT_DOUBLE_EQ(ide.at("ratio").get<double>(), ideOurs / sceneOnly) << ide.dump();
  const auto& viewports = report.at("ide_viewports");
  ASSERT_EQ(viewports.size(), 1u) << report.dump();
  const auto& measured = viewports.at(0);
  EXPECT_DOUBLE_EQ(measured.at("ours_ms").get<double>(), ideOurs);
  EXPECT_EQ(measured.at("width").get<int>(), 1600);
  EXPECT_EQ(measured.at("height").get<int>(), 1000);
  // The Viewport is a part of the window, and the scene alone is drawn at its size.
  EXPECT_GT(measured.at("scene_width").get<int>(), 100);
  EXPECT_LT(measured.at("scene_width").get<int>(), 1600);
  EXPECT_GT(measured.at("scene_height").get<int>(), 100);
  EXPECT_LT(measured.at("scene_height").get<int>(), 1000);
  EXPECT_FALSE(measured.at("viewport").get<std::string>().empty());
  // Where the time goes: the panels alone (the scene not redrawn) cost less
  // than the frame that also draws the scene, and each submission ends
  // before its glFinish does.
  const double panels = measured.at("panels_only_ms").get<double>();
  EXPECT_GT(panels, 0.0) << measured.dump();
  EXPECT_LT(panels, ideOurs) << measured.dump();
  EXPECT_LE(measured.at("ours_submit_ms").get<double>(), ideOurs) << measured.dump();
  EXPECT_LE(measured.at("panels_only_submit_ms").get<double>(), panels) << measured.dump();
  EXPECT_GT(measured.at("panels_draw_commands").get<int>(), 0) << measured.dump();
  EXPECT_GT(measured.at("panels_vertices").get<int>(), 0) << measured.dump();
  const auto& scenes = report.at("scenes");
  ASSERT_TRUE(scenes.is_array());
  std::set<std::string> names;
  for (const auto& scene : scenes) {
    EXPECT_EQ(keys(scene),
              (std::set<std::string>{"name", "width", "height", "samples", "ours_ms", "floor_ms", "ratio"}));
    names.insert(scene.at("name").get<std::string>());
    EXPECT_EQ(scene.at("width").get<int>(), 64);
    EXPECT_EQ(scene.at("height").get<int>(), 36);
    const double ours = scene.at("ours_ms").get<double>(), floor = scene.at("floor_ms").get<double>();
    const double ratio = scene.at("ratio").get<double>();
    EXPECT_GT(ours, 0.0) << scene.dump();
    EXPECT_GT(floor, 0.0) << scene.dump();
    EXPECT_TRUE(std::isfinite(ratio) && ratio > 0.0) << scene.dump();
    EXPECT_DOUBLE_EQ(ratio, ours / floor) << scene.dump();
  }
  EXPECT_EQ(names, (std::set<std::string>{"plane256-phong-64x36-msaa4", "plane256-phong-64x36-msaa0",
                                          "plasma-quad-64x36-msaa4", "plasma-quad-64x36-msaa0"}));
}

// binary empty: the program (PS_APP_BINARY).
void runQuick(const std::string& binary, const std::vector<std::string>& args) {
  const fs::path json = fs::temp_directory_path() / ("ps_bench_frames_" + std::to_string(::getpid()) + ".json");
  std::vector<std::string> all = args;
  for (const char* a : {"--quick", "--size", "64x36", "--frames", "3", "--json"}) all.push_back(a);
  all.push_back(json.string());
  const auto run = binary.empty() ? ps::test::runProgram(all) : ps::test::runBinary(binary, all);
  ASSERT_EQ(run.exitCode, 0) << run.output;
  EXPECT_NE(run.output.find("| plane256-phong-64x36-msaa4 | 3 |"), std::string::npos) << run.output;
  std::ifstream in(json);
  const auto report = nlohmann::json::parse(in, nullptr, false);
  fs::remove(json);
  expectQuickReport(report);
}

TEST(BenchFrames, QuickRunWritesTheIssuesShapeWithFinitePositiveRatios) {
  PS_REQUIRE_GL_CONTEXT();
  runQuick("", {"bench", "frames"});
}

TEST(BenchFrames, TheTravellingBinaryRunsTheSame) {
  PS_REQUIRE_GL_CONTEXT();
  runQuick(PS_BENCH_BINARY, {"frames"});
}

// --scene picks what is measured: a scene's name leaves the IDE out, and
// "ide" (which no scene's name holds) measures the IDE alone.
nlohmann::json runScene(const std::string& scene) {
  const fs::path json = fs::temp_directory_path() / ("ps_bench_frames_scene_" + std::to_string(::getpid()) + ".json");
  const auto run = ps::test::runBinary(PS_BENCH_BINARY, {"frames", "--quick", "--size", "64x36", "--frames", "3",
                                                         "--scene", scene, "--json", json.string()});
  EXPECT_EQ(run.exitCode, 0) << run.output;
  std::ifstream in(json);
  auto report = nlohmann::json::parse(in, nullptr, false);
  fs::remove(json);
  return report;
}

TEST(BenchFrames, SceneChoosesTheScenesOrTheIdeAlone) {
  PS_REQUIRE_GL_CONTEXT();
  const auto plasma = runScene("plasma");
  ASSERT_TRUE(plasma.is_object());
  EXPECT_EQ(plasma.at("scenes").size(), 2u) << plasma.dump();
  EXPECT_TRUE(plasma.at("ide").is_null()) << plasma.dump();
  EXPECT_TRUE(plasma.at("objects_one_by_one").is_null()) << plasma.dump();
  const auto ide = runScene("ide");
  ASSERT_TRUE(ide.is_object());
  EXPECT_TRUE(ide.at("scenes").empty()) << ide.dump();
  EXPECT_TRUE(ide.at("ide").is_object()) << ide.dump();
}

}  // namespace
