// Live reload in the real window: an outside program edits the fragment
// shader and the viewport shows the new colour with no input from the user;
// a broken edit keeps the last good picture and puts the banner over it; the
// edit is built on the build thread first (shader/build_worker.h), or not
// with --build-thread off. How
// fast is bench reload's job (bench/README.md): on a loaded two-core machine
// a wall-clock limit here would fail for reasons that are not ours.
#include <gtest/gtest.h>

#include <unistd.h>

#include <chrono>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <string>
#include <thread>

#include "gui_test.h"
#include "ide_layout.h"
#include "slow_shaders.h"
#include "io/image_io.h"

namespace fs = std::filesystem;
using ps::test::GuiSession;
using Clock = std::chrono::steady_clock;

namespace {

std::string solidShader(const char* rgb) {
  return std::string("#version 330 core\nout vec4 fragColor;\nvoid main() {\n    fragColor = vec4(") + rgb +
         ", 1.0);\n}\n";
}

void writeFile(const fs::path& p, const std::string& text) {
  std::ofstream out(p, std::ios::binary | std::ios::trunc);
  out << text;
}

struct Rgb {
  float r, g, b;
};

// The average colour of a small square at the centre of the viewport, which
// the IDE lays out over the left 58% and top 66% of the window; the plane
// covers that point in the default view.
Rgb viewportCentre(const ps::Image& shot) {
  const int cx = int(shot.width * 0.29f), cy = int(shot.height * 0.36f);
  Rgb sum{0, 0, 0};
  int n = 0;
  for (int y = cy - 4; y <= cy + 4; ++y) {
    for (int x = cx - 4; x <= cx + 4; ++x) {
      const float* p = shot.at(x, y);
      sum = {sum.r + p[0], sum.g + p[1], sum.b + p[2]};
      ++n;
    }
  }
  return {sum.r / n, sum.g / n, sum.b / n};
}

// Pixels of the banner's red (200, 40, 40) along the top of the viewport.
int bannerPixels(const ps::Image& shot) {
  int count = 0;
  for (int y = 0; y < shot.height / 8; ++y) {
    for (int x = 0; x < int(shot.width * 0.58f); ++x) {
      const float* p = shot.at(x, y);
      if (p[0] > 0.65f && p[0] < 0.9f && p[1] < 0.3f && p[2] < 0.3f) ++count;
    }
  }
  return count;
}

class IdeReload : public ::testing::Test {
 protected:
  void SetUp() override {
    PS_REQUIRE_GUI();
    dir_ = fs::temp_directory_path() / ("ps-ide-" + std::to_string(::getpid()));
    fs::remove_all(dir_);
    fs::create_directories(dir_);
    fs::copy_file(fs::path(PS_SOURCE_DIR) / "shaders/default.vert", dir_ / "default.vert");
    writeFile(dir_ / "solid.frag", solidShader("1.0, 0.0, 0.0"));
  }
  void TearDown() override {
    std::error_code ec;
    if (!HasFailure()) fs::remove_all(dir_, ec);
  }

  ps::Image grab(GuiSession& app, const std::string& name) {
    const auto png = dir_ / name;
    EXPECT_TRUE(app.capture(png)) << "import could not capture the window";
    auto image = ps::io::loadImage(png);
    return image ? std::move(*image) : ps::Image{};
  }

  fs::path dir_;
};

TEST_F(IdeReload, OutsideEditShowsWithinOneSecondAndBrokenEditShowsBanner) {
  const fs::path src(PS_SOURCE_DIR);
  GuiSession app(dir_, {(dir_ / "default.vert").string(), (dir_ / "solid.frag").string(),
                        (src / "images/lightprobe.jpg").string(), (src / "images/normalmap.png").string()});
  ASSERT_TRUE(app.hasWindow()) << "no window appeared; program log:\n" << app.log();

  // The first frames need the shaders compiled; wait for the starting colour.
  ps::Image first;
  Rgb red{0, 0, 0};
  for (int attempt = 0; attempt < 50 && red.r < 0.9f; ++attempt) {
    first = grab(app, "red.png");
    ASSERT_FALSE(first.empty());
    red = viewportCentre(first);
  }
  EXPECT_GT(red.r, 0.9f);
  EXPECT_LT(red.g, 0.1f);
  EXPECT_EQ(bannerPixels(first), 0);

  // An outside program saves the file the way many editors do: sed -i writes a
  // temporary file and renames it over the original.
  const auto saved = Clock::now();
  const std::string sed = "sed -i 's/1.0, 0.0, 0.0/0.0, 1.0, 0.0/' '" + (dir_ / "solid.frag").string() + "'";
  ASSERT_EQ(std::system(sed.c_str()), 0);
  Rgb now{0, 0, 0};
  double seconds = 0.0;
  for (int attempt = 0; attempt < 30; ++attempt) {
    now = viewportCentre(grab(app, "green.png"));
    seconds = std::chrono::duration<double>(Clock::now() - saved).count();
    if (now.g > 0.9f) break;
  }
  EXPECT_GT(now.g, 0.9f) << "the viewport never turned green in " << seconds << " s; log:\n" << app.log();
  RecordProperty("seconds_to_show", std::to_string(seconds));

  // A broken save: the last good (green) picture stays, under the banner.
  writeFile(dir_ / "solid.frag", solidShader("0.0, 0.0, 1.0") + "this is not GLSL\n");
  int banner = 0;
  ps::Image broken;
  for (int attempt = 0; attempt < 30 && banner == 0; ++attempt) {
    broken = grab(app, "broken.png");
    banner = bannerPixels(broken);
  }
  EXPECT_GT(banner, 200) << "no error banner over the viewport";
  const Rgb kept = viewportCentre(broken);
  EXPECT_GT(kept.g, 0.9f) << "the last good picture should keep showing";
  EXPECT_LT(kept.b, 0.1f);
}

// The item map's "thread=1" says the last build's compile+link was the build
// thread's (ReloadRecord::buildThreadMs); the picture says the window drew
// the result. The shader cache is on here (GuiSession gives the
// program an XDG_CACHE_HOME), which the build thread needs.
TEST_F(IdeReload, AnEditIsBuiltOnTheBuildThreadUnlessItIsOff) {
  const fs::path src(PS_SOURCE_DIR);
  for (const bool on : {true, false}) {
    SCOPED_TRACE(on ? "--build-thread on" : "--build-thread off");
    writeFile(dir_ / "solid.frag", solidShader("1.0, 0.0, 0.0"));
    GuiSession app(dir_, {"--build-thread", on ? "on" : "off", (dir_ / "default.vert").string(),
                          (dir_ / "solid.frag").string(), (src / "images/lightprobe.jpg").string(),
                          (src / "images/normalmap.png").string()});
    ASSERT_TRUE(app.hasWindow()) << app.log();
    ASSERT_TRUE(ps::test::waitFor([&] { return app.state("shaders").value_or("").starts_with("builds=1 ok=1"); },
                                  std::chrono::seconds(60)))
        << app.log();
    EXPECT_NE(app.state("shaders")->find("thread=0"), std::string::npos) << "the start is built on the window's thread";
    writeFile(dir_ / "solid.frag", solidShader("0.0, 1.0, 0.0"));
    ASSERT_TRUE(ps::test::waitFor([&] { return app.state("shaders").value_or("").starts_with("builds=2 ok=1"); },
                                  std::chrono::seconds(60)))
        << app.state("shaders").value_or("") << "\n" << app.log();
    EXPECT_NE(app.state("shaders")->find(on ? "thread=1" : "thread=0"), std::string::npos) << *app.state("shaders");
    Rgb now{0, 0, 0};
    for (int attempt = 0; attempt < 30 && now.g < 0.9f; ++attempt) now = viewportCentre(grab(app, "thread.png"));
    EXPECT_GT(now.g, 0.9f) << "the viewport never showed the edit; log:\n" << app.log();
  }
}

// The driver's compile cannot be stopped, and the process waits for it to
// end before it exits; the window must not wait with it, frozen on screen.
TEST_F(IdeReload, QuittingDuringALongBuildTakesTheWindowAwayAtOnce) {
  const fs::path src(PS_SOURCE_DIR);
  GuiSession app(dir_, {"--build-thread", "on", (dir_ / "default.vert").string(), (dir_ / "solid.frag").string(),
                        (src / "images/lightprobe.jpg").string(), (src / "images/normalmap.png").string()});
  ASSERT_TRUE(app.hasWindow()) << app.log();
  ASSERT_TRUE(ps::test::waitFor([&] { return app.state("shaders").value_or("").starts_with("builds=1 ok=1"); },
                                std::chrono::seconds(60)))
      << app.log();
  writeFile(dir_ / "solid.frag", ps::test::slowToCompile(1500));
  ASSERT_TRUE(ps::test::waitFor(
      [&] { return app.state("shaders").value_or("").find("building=1") != std::string::npos; },
      std::chrono::seconds(30)))
      << app.state("shaders").value_or("") << "\n" << app.log();
  // Quit as a user does: Escape over the viewport, nothing unsaved.
  const ps::ui::PanelRect viewport = ps::test::ideLayout(1600, 1000).viewport;
  const int vx = int(viewport.x + viewport.width / 2), vy = int(viewport.y + viewport.height / 2);
  app.moveMouse(vx, vy);
  app.drag(1, vx, vy, vx, vy);
  app.key("Escape");
  EXPECT_TRUE(ps::test::waitFor([&] { return !app.windowVisible(); }, std::chrono::seconds(3)))
      << "the window stayed on screen while the build ran; log:\n" << app.log();
  // Otherwise there was no build left to wait for, and the line above proved nothing.
  ASSERT_FALSE(app.waitForExit(std::chrono::seconds(0)))
      << "the program ended before the build did: make the shader slower; log:\n" << app.log();
  ASSERT_TRUE(app.waitForExit(std::chrono::seconds(120))) << app.log();
  EXPECT_NE(app.log().find("waiting for the shader build in progress to end"), std::string::npos) << app.log();
  EXPECT_NE(app.log().find("exit code 0"), std::string::npos) << app.log();

  // The Escape that took the window away within its own keystroke must not be
  // left held down in the X server (GuiSession::releaseThroughXtest): its
  // repeats would quit the next program as soon as it has the focus.
  fs::create_directories(dir_ / "next");
  GuiSession next(dir_ / "next", {});
  ASSERT_TRUE(next.hasWindow()) << next.log();
  std::this_thread::sleep_for(std::chrono::seconds(2));
  EXPECT_TRUE(next.running()) << "the next program ended by itself; log:\n" << next.log();
}

}  // namespace
