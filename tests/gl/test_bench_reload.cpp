// `bench reload` with two saves a style, in both binaries that carry it, so
// that the benchmark cannot rot unseen: every style is measured, each save
// built once and well (a split or half-read save is counted, and must not
// happen), and the figures the README quotes are in the JSON. No time is
// checked against a target; the run's own verdict is only read.
#include <gtest/gtest.h>

#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <set>
#include <string>

#include <nlohmann/json.hpp>

#include "gl_fixture.h"
#include "run_program.h"

namespace {

namespace fs = std::filesystem;

void expectQuickReload(const nlohmann::json& report, bool buildThread) {
  ASSERT_TRUE(report.is_object()) << report.dump();
  EXPECT_EQ(report.at("build_thread").get<bool>(), buildThread);
  EXPECT_EQ(report.at("saves_per_style").get<int>(), 2);
  EXPECT_TRUE(report.at("shader_cache").get<std::string>().starts_with("on")) << report.at("shader_cache");
  EXPECT_EQ(report.at("watcher").at("debounce_ms").get<int>(), 8) << "the window's own debounce";
  std::set<std::string> styles;
  for (const auto& style : report.at("styles")) {
    const std::string key = style.at("style").get<std::string>();
    styles.insert(key);
    EXPECT_EQ(style.at("measured").get<int>(), 2) << key;
    EXPECT_EQ(style.at("timeouts").get<int>(), 0) << key;
    EXPECT_EQ(style.at("failed_builds").get<int>(), 0) << key;
    EXPECT_EQ(style.at("extra_rebuilds").get<int>(), 0) << key;
    for (const char* metric : {"latency_ms", "compile_link_ms", "ours_ms", "ours_after_save_ms"})
      EXPECT_GT(style.at(metric).at("p99").get<double>(), 0.0) << key << " " << metric;
    // The two are taken from different clocks' readings (the record's
    // latency, the poll's start), so equal ones may differ in the last digit.
    EXPECT_LE(style.at("ours_after_save_ms").at("p99").get<double>(),
              style.at("ours_ms").at("p99").get<double>() + 0.05)
        << key << ": the save's end comes after its first event";
    // The build thread's compile is reported as its own, and only with it.
    const double worker = style.at("build_thread_ms").at("p50").get<double>();
    if (buildThread) {
      EXPECT_GT(worker, 0.0) << key;
    } else {
      EXPECT_EQ(worker, 0.0) << key;
    }
    EXPECT_GT(style.at("render_thread_stall_ms").at("p50").get<double>(), 0.0) << key;
  }
  EXPECT_EQ(styles, (std::set<std::string>{"in_place", "rename", "pieces", "recreate", "undo"}));
  EXPECT_TRUE(report.at("target").at("met").is_boolean());
}

void runQuick(const std::string& binary, const std::vector<std::string>& args, bool buildThread = true) {
  const fs::path json = fs::temp_directory_path() / ("ps_bench_reload_" + std::to_string(::getpid()) + ".json");
  std::vector<std::string> all = args;
  for (const char* a : {"--saves", "2", "--size", "64x36", "--json"}) all.push_back(a);
  all.push_back(json.string());
  const auto run = binary.empty() ? ps::test::runProgram(all) : ps::test::runBinary(binary, all);
  ASSERT_EQ(run.exitCode, 0) << run.output;
  EXPECT_NE(run.output.find("| undo: in place, back to a text seen before | 2 |"), std::string::npos) << run.output;
  std::ifstream in(json);
  const auto report = nlohmann::json::parse(in, nullptr, false);
  fs::remove(json);
  expectQuickReload(report, buildThread);
}

TEST(BenchReload, TwoSavesInEveryStyleEachBuildOnce) {
  PS_REQUIRE_GL_CONTEXT();
  runQuick("", {"bench", "reload"});
}

TEST(BenchReload, WithoutTheBuildThreadTheRenderThreadCompiles) {
  PS_REQUIRE_GL_CONTEXT();
  runQuick("", {"bench", "reload", "--build-thread", "off"}, false);
}

TEST(BenchReload, TheTravellingBinaryRunsTheSame) {
  PS_REQUIRE_GL_CONTEXT();
  runQuick(PS_BENCH_BINARY, {"reload"});
}

}  // namespace
