// The light probe's "Make a mirror-ball probe" in the real window (issue
// 12): an equirectangular image in the light probe slot becomes a
// mirror-ball probe next to it (never over a file that is there), the slot
// then shows the new file, and a square image is refused in the slot's words.
#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <string>

#include "file_helpers.h"
#include "gui_test.h"
#include "io/image_io.h"

namespace fs = std::filesystem;
using ps::test::GuiSession;
using ps::test::waitFor;

namespace {

class ProbeButton : public ::testing::Test {
 protected:
  void SetUp() override {
    PS_REQUIRE_GUI();
    dir_ = fs::temp_directory_path() / ("ps-gui-probe-" + std::to_string(::getpid()));
    fs::remove_all(dir_);
    fs::create_directories(dir_);
    // Sky above, ground below: the ball's top half is bright, its bottom dark.
    ps::Image pano(256, 128, 3);
    for (int y = 0; y < pano.height; ++y)
      for (int x = 0; x < pano.width; ++x)
        for (int c = 0; c < 3; ++c) pano.at(x, y)[c] = y < pano.height / 2 ? 0.9f : 0.1f;
    ASSERT_TRUE(ps::io::writeImage(dir_ / "pano.png", pano));
    ps::test::writeFile(dir_ / "pano_ball.png", "taken");  // the first name is taken: never overwritten
  }
  void TearDown() override {
    std::error_code ec;
    if (!HasFailure()) fs::remove_all(dir_, ec);
  }
  fs::path dir_;
};

TEST_F(ProbeButton, MakesAMirrorBallProbeNextToTheImageAndLoadsIt) {
  const fs::path shaders(PS_SOURCE_DIR "/shaders");
  GuiSession app(dir_, {"--window-size", "1600x1000", (shaders / "default.vert").string(),
                        (shaders / "lightprobe.frag").string(),
                        (dir_ / "pano.png").string()});
  ASSERT_TRUE(app.hasWindow()) << app.log();
  // Room in the panel for both texture slots: the open groups above close.
  ASSERT_TRUE(app.clickItem("Set by the app", "Uniforms")) << app.log();
  ASSERT_TRUE(app.clickItem("Light probe", "Uniforms")) << app.log();
  ASSERT_TRUE(app.clickItem("Textures", "Uniforms")) << app.log();
  ASSERT_TRUE(app.clickItem("Make a mirror-ball probe", "Uniforms")) << app.log();
  const fs::path made = dir_ / "pano_ball-2.png";
  ASSERT_TRUE(waitFor([&] { return fs::exists(made); }, std::chrono::seconds(60))) << app.log();
  EXPECT_EQ(ps::test::readFile(dir_ / "pano_ball.png"), "taken");
  // The slot shows the new file once it is read.
  ASSERT_TRUE(waitFor(
      [&] {
        const std::string textures = app.state("textures").value_or("");
        return textures.find("lightProbe=loaded") != std::string::npos &&
               textures.find("lightProbeFile=pano_ball-2.png") != std::string::npos;
      },
      std::chrono::seconds(30)))
      << app.state("textures").value_or("") << "\n" << app.log();
  auto ball = ps::io::loadImage(made);
  ASSERT_TRUE(ball.ok()) << ball.error();
  ASSERT_EQ(ball->width, 512);
  // The sky is at the ball's top (row 0 of the image), the ground at its bottom.
  EXPECT_GT(ball->at(256, 100)[0], ball->at(256, 412)[0]);
}

}  // namespace
