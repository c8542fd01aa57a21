// The memory of the driver's logs (shader/driver_log_memory.h) and where the
// program puts the shader cache (shader/shader_cache.h). No GL: the memory is
// files, and the plan is a function of the environment.
#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <map>
#include <string>

#include "shader/driver_log_memory.h"
#include "shader/shader_cache.h"

namespace {

namespace fs = std::filesystem;
using ps::live::DriverLogMemory;

class DriverLogMemoryTest : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = fs::temp_directory_path() / ("ps_driver_logs_" + std::to_string(::getpid()));
    fs::remove_all(dir_);
  }
  void TearDown() override { fs::remove_all(dir_); }
  fs::path dir_;
};

TEST_F(DriverLogMemoryTest, AnEmptyLogGetsTheWordsFiledUnderItsKey) {
  const auto key = DriverLogMemory::key("llvmpipe\n4.5", "fragment", {"#version 330\n", "void main() {}\n"});
  {
    DriverLogMemory memory(dir_ / "logs");
    EXPECT_EQ(memory.recall(key, ""), "") << "nothing filed yet";
    EXPECT_FALSE(fs::exists(dir_ / "logs")) << "an empty log is not worth a directory";
    EXPECT_EQ(memory.recall(key, "0:2(3): warning: x\n"), "0:2(3): warning: x\n");
  }
  DriverLogMemory later(dir_ / "logs");  // another run
  EXPECT_EQ(later.recall(key, ""), "0:2(3): warning: x\n");
  EXPECT_EQ(later.recall(key ^ 1, ""), "") << "another key has nothing";
  EXPECT_EQ(later.recall(key, "0:2(3): warning: y\n"), "0:2(3): warning: y\n") << "new words replace the old";
  EXPECT_EQ(later.recall(key, ""), "0:2(3): warning: y\n");
  EXPECT_TRUE(later.lastProblem().empty()) << later.lastProblem();
}

TEST(DriverLogKey, EveryPartCounts) {
  const auto base = DriverLogMemory::key("d", "vertex", {"ab", "c"});
  EXPECT_EQ(base, DriverLogMemory::key("d", "vertex", {"ab", "c"}));
  EXPECT_NE(base, DriverLogMemory::key("d2", "vertex", {"ab", "c"})) << "another driver";
  EXPECT_NE(base, DriverLogMemory::key("d", "fragment", {"ab", "c"})) << "another stage";
  EXPECT_NE(base, DriverLogMemory::key("d", "vertex", {"a", "bc"})) << "the same bytes, split otherwise";
  EXPECT_NE(base, DriverLogMemory::key("d", "vertex", {"ab", "c", ""})) << "one more string";
}

TEST_F(DriverLogMemoryTest, AFileThatCannotBeWrittenIsNamedNotThrown) {
  fs::create_directories(dir_);
  std::ofstream(dir_ / "file") << "x";  // a file where the directory should be
  DriverLogMemory memory(dir_ / "file" / "logs");
  EXPECT_EQ(memory.recall(1, "warning: w\n"), "warning: w\n") << "the words are shown all the same";
  EXPECT_FALSE(memory.lastProblem().empty());
}

using Env = std::map<std::string, std::string>;
ps::live::ShaderCachePlan planFor(const Env& env) {
  return ps::live::planShaderCache([&env](const char* name) -> std::optional<std::string> {
    const auto it = env.find(name);
    return it == env.end() ? std::nullopt : std::optional<std::string>(it->second);
  });
}
using Set = std::vector<std::pair<std::string, std::string>>;

TEST(ShaderCachePlan, OwnDirectoryUnderTheXdgCacheOrHome) {
  auto plan = planFor({{"XDG_CACHE_HOME", "/x/cache"}, {"HOME", "/home/u"}});
  EXPECT_EQ(plan.set, (Set{{"MESA_SHADER_CACHE_DIR", "/x/cache/programmable-shading/mesa"}}));
  EXPECT_EQ(plan.driverLogs, "/x/cache/programmable-shading/driver-logs");
  EXPECT_EQ(plan.makeDirectory, "/x/cache/programmable-shading");

  plan = planFor({{"XDG_CACHE_HOME", "relative"}, {"HOME", "/home/u"}});
  EXPECT_EQ(plan.driverLogs, "/home/u/.cache/programmable-shading/driver-logs") << "a relative XDG path is ignored";
}

TEST(ShaderCachePlan, TheUsersChoiceIsKept) {
  auto plan = planFor({{"HOME", "/home/u"}, {"MESA_SHADER_CACHE_DIR", "/mine"}});
  EXPECT_TRUE(plan.set.empty()) << "their directory stays";
  EXPECT_EQ(plan.driverLogs, "/home/u/.cache/programmable-shading/driver-logs");
  plan = planFor({{"HOME", "/home/u"}, {"MESA_SHADER_CACHE_DISABLE", "true"}});
  EXPECT_EQ(plan.set, (Set{{"MESA_SHADER_CACHE_DIR", "/home/u/.cache/programmable-shading/mesa"}}))
      << "where it would be, had they not turned it off";
}

TEST(ShaderCachePlan, NoWhereToKeepLogsTurnsTheCacheOff) {
  const auto plan = planFor({});
  EXPECT_EQ(plan.set, (Set{{"MESA_SHADER_CACHE_DISABLE", "true"}}));
  EXPECT_TRUE(plan.driverLogs.empty());
}

}  // namespace
