// `ProgrammableShading bench startup` runs its pairs as whole processes and
// reports them: one run, headless (the window pair needs a display and is
// left out without one). Only the report's shape is checked, never a time.
#include <gtest/gtest.h>

#include <unistd.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <optional>
#include <sstream>
#include <string>

#include <nlohmann/json.hpp>

#include "gl_fixture.h"
#include "run_program.h"

namespace {

namespace fs = std::filesystem;

TEST(BenchStartup, OneHeadlessRunReportsEveryPairWithItsRatio) {
  PS_REQUIRE_GL_CONTEXT();
  const fs::path json = fs::temp_directory_path() / ("ps_bench_startup_" + std::to_string(::getpid()) + ".json");
  std::optional<std::string> display;
  if (const char* d = std::getenv("DISPLAY")) display = d;
  ::unsetenv("DISPLAY");
  const auto run = ps::test::runProgram({"bench", "startup", "--runs", "1", "--json", json.string()});
  if (display) ::setenv("DISPLAY", display->c_str(), 1);
  ASSERT_EQ(run.exitCode, 0) << run.output;
  EXPECT_NE(run.output.find("| --help | 1 |"), std::string::npos) << run.output;
  EXPECT_NE(run.output.find("| render 64x64 | 1 |"), std::string::npos) << run.output;
  EXPECT_EQ(run.output.find("window first frame"), std::string::npos) << run.output;

  std::ifstream in(json);
  const auto report = nlohmann::json::parse(in, nullptr, false);
  fs::remove(json);
  ASSERT_TRUE(report.is_array()) << "no JSON in " << json;
  ASSERT_EQ(report.size(), 2u);
  for (const auto& pair : report) {
    EXPECT_GT(pair.at("ours_wall_ms_p50").get<double>(), 0.0) << pair.dump();
    EXPECT_GT(pair.at("floor_wall_ms_p50").get<double>(), 0.0) << pair.dump();
    EXPECT_DOUBLE_EQ(pair.at("ratio_of_p50").get<double>(),
                     pair.at("ours_wall_ms_p50").get<double>() / pair.at("floor_wall_ms_p50").get<double>());
  }
}

}  // namespace
