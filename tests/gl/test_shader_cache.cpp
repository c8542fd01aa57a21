// Mesa's shader cache is on in the program (shader/shader_cache.h), and a
// shader that warns must still warn on every run: the cache skips the
// compile of a text it has seen and the driver's log comes back empty, so
// the program files each log itself (shader/driver_log_memory.h).
//
// Each run is the real program, `render`, in a cache directory of the
// test's own (XDG_CACHE_HOME), with the environment's cache settings
// removed so that the program's own choice is what is tested.
#include <gtest/gtest.h>
#include <unistd.h>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <string>

#include "gl_fixture.h"
#include "run_program.h"

namespace {

namespace fs = std::filesystem;

class ShaderCache : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = fs::temp_directory_path() / ("ps_shader_cache_" + std::to_string(::getpid()));
    fs::remove_all(dir_);
    ASSERT_TRUE(fs::create_directories(dir_));
    // phong.frag with a function that reads a local never written: Mesa's
    // warning, on the line of that function.
    std::string text = ps::test::readFileText(ps::test::sourcePath("shaders/phong.frag"));
    const auto main = text.find("void main()");
    ASSERT_NE(main, std::string::npos);
    warnLine_ = 1 + int(std::count(text.begin(), text.begin() + long(main), '\n'));
    text.insert(main, "float warnMe() { float u; return u; }\n");
    std::ofstream(dir_ / "warns.frag") << text;
  }
  void TearDown() override { fs::remove_all(dir_); }

  ps::test::RunResult render(const std::string& out) const {
    const std::string wrapper = "env -u MESA_SHADER_CACHE_DISABLE -u MESA_SHADER_CACHE_DIR XDG_CACHE_HOME='" +
                                (dir_ / "cache").string() + "'";
    return ps::test::runProgramWrapped(wrapper, {"render", ps::test::sourcePath("shaders/default.vert").string(),
                                                 (dir_ / "warns.frag").string(), "--size", "32x32", "--out",
                                                 (dir_ / out).string()});
  }
  std::string warning() const { return "warns.frag:" + std::to_string(warnLine_) + ":"; }
  fs::path cacheRoot() const { return dir_ / "cache" / "programmable-shading"; }

  fs::path dir_;
  int warnLine_ = 0;
};

bool holdsFiles(const fs::path& dir) {
  std::error_code ec;
  for (auto it = fs::recursive_directory_iterator(dir, ec); !ec && it != fs::recursive_directory_iterator(); ++it)
    if (it->is_regular_file()) return true;
  return false;
}

TEST_F(ShaderCache, AWarningComesBackWhenTheDriverSkipsTheCompile) {
  PS_REQUIRE_GL_CONTEXT();
  const auto first = render("first.png");
  ASSERT_EQ(first.exitCode, 0) << first.output;
  ASSERT_NE(first.output.find(warning()), std::string::npos) << "the first run must warn:\n" << first.output;
  EXPECT_TRUE(holdsFiles(cacheRoot() / "mesa")) << "the driver's cache was not on, in the program's directory";
  EXPECT_TRUE(holdsFiles(cacheRoot() / "driver-logs")) << "no log was filed";

  const auto second = render("second.png");
  ASSERT_EQ(second.exitCode, 0) << second.output;
  EXPECT_NE(second.output.find(warning()), std::string::npos) << "the cached compile lost its warning:\n"
                                                                << second.output;

  // The control: without the filed logs, the cached compile says nothing.
  // If it warns here the driver keeps its own words on a cache hit, and
  // the memory has nothing to do on it; this test would then need another
  // way to tell that the memory works.
  fs::remove_all(cacheRoot() / "driver-logs");
  const auto control = render("control.png");
  ASSERT_EQ(control.exitCode, 0) << control.output;
  EXPECT_EQ(control.output.find(warning()), std::string::npos)
      << "the driver warned on a cached compile by itself:\n" << control.output;
}

}  // namespace
