// The hostile corpus (tests/corpus) in the window: each broken shader saved
// over the one on screen is a failed build, told in the Log, and the session
// goes on: the last good picture stays, and the good shader saved after it
// shows. The build's outcome is read from the item map's "shaders" state
// (app/ui/ide_app.cpp), the picture from a capture.
#include <gtest/gtest.h>

#include <filesystem>
#include <string>

#include "file_helpers.h"
#include "gui_test.h"
#include "image_helpers.h"
#include "slow_shaders.h"
#include "io/image_io.h"

namespace fs = std::filesystem;
using ps::test::GuiSession;

namespace {

std::string solid(const char* rgb) {
  return std::string("#version 330 core\nout vec4 fragColor;\nvoid main() { fragColor = vec4(") + rgb + ", 1.0); }\n";
}

using ps::test::readFile;
using ps::test::writeFile;

int field(const std::string& state, const std::string& key) { return int(ps::test::stateField(state, key)); }

class HostileWindow : public ::testing::Test {
 protected:
  void SetUp() override {
    PS_REQUIRE_GUI();
    dir_ = fs::temp_directory_path() / ("ps-hostile-" + std::to_string(::getpid()));
    fs::remove_all(dir_);
    fs::create_directories(dir_);
    fs::copy_file(fs::path(PS_SOURCE_DIR) / "shaders/default.vert", dir_ / "default.vert");
    // The corpus's includes are relative to the shader, so they come along.
    for (const char* f : {"cycle_b.glsl", "cycle_c.glsl"})
      fs::copy_file(fs::path(PS_SOURCE_DIR) / "tests/corpus/shaders" / f, dir_ / f);
    fs::create_directories(dir_ / "a_folder.glsl");
    writeFile(dir_ / "shader.frag", solid("1.0, 0.0, 0.0"));
  }
  void TearDown() override {
    std::error_code ec;
    if (!HasFailure()) fs::remove_all(dir_, ec);
  }

  // Waits for the build after `builds` and returns its state line.
  std::string nextBuild(GuiSession& app, int builds) {
    std::string state;
    ps::test::waitFor(
        [&] {
          state = app.state("shaders").value_or("");
          return field(state, "builds") > builds;
        },
        std::chrono::seconds(60));
    return state;
  }

  fs::path dir_;
};

TEST_F(HostileWindow, EveryBrokenSaveFailsInTheLogAndTheNextGoodSaveShows) {
  const fs::path src(PS_SOURCE_DIR);
  GuiSession app(dir_, {(dir_ / "default.vert").string(), (dir_ / "shader.frag").string(),
                        (src / "images/lightprobe.jpg").string(), (src / "images/normalmap.png").string()});
  ASSERT_TRUE(app.hasWindow()) << "no window appeared; program log:\n" << app.log();
  std::string state = nextBuild(app, 0);
  ASSERT_EQ(field(state, "ok"), 1) << state << "\n" << app.log();

  std::string many = "#version 330 core\nout vec4 c;\nvoid main() {\n";
  for (int i = 0; i < 20000; ++i) many += "  float a" + std::to_string(i) + " = undefined" + std::to_string(i) + ";\n";
  many += "}\n";
  const std::pair<const char*, std::string> broken[] = {
      {"empty", readFile(src / "tests/corpus/shaders/empty.frag")},
      {"whitespace", readFile(src / "tests/corpus/shaders/whitespace.frag")},
      {"binary", readFile(src / "tests/corpus/shaders/binary.frag")},
      {"NUL bytes", readFile(src / "tests/corpus/shaders/nul.frag")},
      {"not UTF-8", readFile(src / "tests/corpus/shaders/latin1.frag")},
      {"no main", readFile(src / "tests/corpus/shaders/no_main.frag")},
      {"vertex code", readFile(src / "tests/corpus/shaders/vertex_as_fragment.frag")},
      {"include cycle", readFile(src / "tests/corpus/shaders/cycle_a.frag")},
      {"include missing", readFile(src / "tests/corpus/shaders/include_missing.frag")},
      {"include a folder", readFile(src / "tests/corpus/shaders/include_directory.frag")},
      {"20,000 errors", many},
  };
  int builds = field(state, "builds");
  for (const auto& [name, text] : broken) {
    ASSERT_FALSE(text.empty() && std::string(name) != "empty") << name << ": the corpus file is missing";
    writeFile(dir_ / "shader.frag", text);
    state = nextBuild(app, builds);
    builds = field(state, "builds");
    EXPECT_EQ(field(state, "ok"), 0) << name << ": " << state;
    EXPECT_GT(field(state, "errors"), 0) << name << ": " << state;
    EXPECT_EQ(field(state, "fallback"), 0) << name << ": the last good program should stay: " << state;
  }

  // The session still works: a good save builds and shows.
  writeFile(dir_ / "shader.frag", solid("0.0, 1.0, 0.0"));
  state = nextBuild(app, builds);
  EXPECT_EQ(field(state, "ok"), 1) << state << "\n" << app.log();
  float green = 0.0f;
  for (int attempt = 0; attempt < 30 && green < 0.9f; ++attempt) {
    const fs::path shot = dir_ / "after.png";
    ASSERT_TRUE(app.capture(shot));
    auto image = ps::io::loadImage(shot);
    ASSERT_TRUE(image) << image.error();
    // The viewport's centre (left 58%, top 66% of the window; ide_layout.h).
    green = image->at(int(image->width * 0.29f), int(image->height * 0.36f))[1];
  }
  EXPECT_GT(green, 0.9f) << "the good shader saved after the broken ones does not show";
}

// The watchdog (ui/ide_app.h): a shader whose full frame takes longer than
// --watchdog-ms is dropped for the fallback, and the next good save shows
// again. The slow shader is a few seconds a frame on llvmpipe (a thousand
// sines a pixel), well over the 2.5 s limit here and far under the wait;
// the solid colours around it cost almost nothing. The viewport is full
// quality (4x multisampling): the fast one's frame is a quarter of that.
TEST_F(HostileWindow, AFrameOverTheWatchdogsLimitSwitchesToTheFallbackUntilTheNextGoodSave) {
  const fs::path src(PS_SOURCE_DIR);
  GuiSession app(dir_, {(dir_ / "default.vert").string(), (dir_ / "shader.frag").string(),
                        (src / "images/lightprobe.jpg").string(), (src / "images/normalmap.png").string(),
                        "--watchdog-ms", "2500", "--viewport-quality", "full"});
  ASSERT_TRUE(app.hasWindow()) << "no window appeared; program log:\n" << app.log();
  std::string state = nextBuild(app, 0);
  ASSERT_EQ(field(state, "ok"), 1) << state << "\n" << app.log();
  ASSERT_EQ(field(state, "fallback"), 0) << state;

  writeFile(dir_ / "shader.frag", ps::test::slowToDraw(1000));
  state = nextBuild(app, field(state, "builds"));
  EXPECT_EQ(field(state, "ok"), 1) << "the slow shader should build: " << state;
  ps::test::waitFor(
      [&] {
        state = app.state("shaders").value_or("");
        return field(state, "fallback") == 1;
      },
      std::chrono::seconds(120));
  ASSERT_EQ(field(state, "fallback"), 1) << "the watchdog did not drop the slow shader: " << state << "\n"
                                         << app.log();
  // The fallback's stripes are on screen, with no input.
  EXPECT_GE(ps::test::waitForFallbackPixels(app, dir_ / "dropped.png", 1000), 1000)
      << "the fallback does not draw in place of the dropped shader";

  writeFile(dir_ / "shader.frag", solid("0.0, 1.0, 0.0"));
  state = nextBuild(app, field(state, "builds"));
  EXPECT_EQ(field(state, "ok"), 1) << state;
  EXPECT_EQ(field(state, "fallback"), 0) << "the good save after the watchdog should show: " << state;
}

}  // namespace
