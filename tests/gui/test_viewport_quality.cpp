// View > Viewport quality in the real window (ui/viewport_quality.h): on a
// software renderer (the tests run on llvmpipe) the window starts fast and
// says so in the Log; the menu's full choice draws the scene again in
// RGBA16F with 4x multisampling, the two pictures are the same scene, and
// the choice (and the frame log) outlives a switch to another scene;
// --viewport-quality full
// starts full.
//
// With PS_CAPTURE_DIR set, both captures are copied there, to look at.
#include <gtest/gtest.h>

#include <algorithm>
#include <chrono>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <thread>

#include "gui_test.h"
#include "ide_layout.h"
#include "image_helpers.h"

namespace fs = std::filesystem;
using ps::test::GuiSession;
using ps::test::waitFor;

namespace {

// The pixels of `r` in `image` (clipped to it).
ps::Image cropped(const ps::Image& image, int x0, int y0, int width, int height) {
  ps::Image out(std::max(0, std::min(width, image.width - x0)), std::max(0, std::min(height, image.height - y0)),
                image.channels);
  for (int y = 0; y < out.height; ++y)
    for (int x = 0; x < out.width; ++x)
      for (int c = 0; c < image.channels; ++c) out.at(x, y)[c] = image.at(x0 + x, y0 + y)[c];
  return out;
}

class ViewportQualityWindow : public ::testing::Test {
 protected:
  void SetUp() override {
    PS_REQUIRE_GUI();
    dir_ = fs::temp_directory_path() / ("ps-gui-viewport-quality-" + std::to_string(::getpid()));
    fs::remove_all(dir_);
    fs::create_directories(dir_);
  }
  void TearDown() override {
    std::error_code ec;
    if (!HasFailure()) fs::remove_all(dir_, ec);
  }
  // The scene frames drawn so far, from the frame log's last line.
  long sceneFrames() const {
    std::ifstream in(dir_ / "frames.txt");
    std::string line, last;
    while (std::getline(in, line))
      if (!line.empty() && line[0] != '#') last = line;
    std::istringstream fields(last);
    long index = 0, frames = 0;
    double uiMs = 0;
    int drawn = 0;
    return fields >> index >> uiMs >> drawn >> frames ? frames : 0;
  }
  // The Viewport's pixels once the window has drawn a scene frame more than `after`.
  ps::Image viewportAfter(GuiSession& app, long after, const std::string& name) {
    EXPECT_TRUE(waitFor([&] { return sceneFrames() > after; }, std::chrono::seconds(60))) << app.log();
    std::this_thread::sleep_for(std::chrono::milliseconds(500));  // the frame's swap
    const fs::path png = dir_ / name;
    EXPECT_TRUE(app.capture(png)) << app.log();
    ps::test::keepCapture(png, "viewport-quality");
    const ps::ui::PanelRect v = ps::test::ideLayout(1600, 1000).viewport;
    return cropped(ps::test::loadPicture(png), int(v.x) + 8, int(v.y) + 40, int(v.width) - 16, int(v.height) - 48);
  }
  fs::path dir_;
};

TEST_F(ViewportQualityWindow, ASoftwareRendererStartsFastAndTheMenuDrawsFull) {
  GuiSession app(dir_, {"--window-size", "1600x1000", "--frame-log", (dir_ / "frames.txt").string()});
  ASSERT_TRUE(app.hasWindow()) << app.log();
  ASSERT_TRUE(waitFor([&] { return app.state("viewport") == std::string("fast=1 samples=0"); },
                      std::chrono::seconds(30)))
      << "the window did not start fast on llvmpipe: " << app.state("viewport").value_or("no state") << "\n"
      << app.log();
  EXPECT_NE(app.log().find("draws in software: the Viewport is fast (RGBA8, no multisampling)"), std::string::npos)
      << app.log();
  const ps::Image fast = viewportAfter(app, 0, "fast.png");

  const long before = sceneFrames();
  ASSERT_TRUE(app.clickItem("View")) << app.log();
  ASSERT_TRUE(waitFor([&] { return app.findItem("Viewport quality").has_value(); }, std::chrono::seconds(20)));
  ASSERT_TRUE(app.clickItem("Viewport quality")) << app.log();
  const std::string full = "Full (RGBA16F, 4x multisampling)";
  ASSERT_TRUE(waitFor([&] { return app.findItem(full).has_value(); }, std::chrono::seconds(20))) << app.log();
  ASSERT_TRUE(app.clickItem(full)) << app.log();
  ASSERT_TRUE(waitFor([&] { return app.state("viewport") == std::string("fast=0 samples=4"); },
                      std::chrono::seconds(20)))
      << app.state("viewport").value_or("no state");
  const ps::Image drawnFull = viewportAfter(app, before, "full.png");
  // The same scene: only the plane's far edge and 8-bit rounding differ.
  EXPECT_LT(ps::test::meanDifference(fast, drawnFull), 0.01);

  // A scene opened in the same window (File > Examples) keeps the choice.
  ASSERT_TRUE(app.clickItem("File")) << app.log();
  ASSERT_TRUE(app.clickItem("Examples")) << app.log();
  ASSERT_TRUE(app.clickItem("materials")) << app.log();
  ASSERT_TRUE(waitFor([&] { return app.state("objects").value_or("").find("rows=") != std::string::npos; },
                      std::chrono::seconds(60)))
      << app.log();
  EXPECT_EQ(app.state("viewport").value_or("no state"), "fast=0 samples=4");
  // The frame log goes on after the switch: both scenes' frames, each under its header.
  std::ifstream in(dir_ / "frames.txt");
  int headers = 0, frames = 0;
  for (std::string line; std::getline(in, line);) (line.starts_with("# frame") ? headers : frames) += 1;
  EXPECT_EQ(headers, 2);
  EXPECT_GT(frames, 4);
}

TEST_F(ViewportQualityWindow, TheCommandLineCanAskForFull) {
  GuiSession app(dir_, {"--viewport-quality", "full"});
  ASSERT_TRUE(app.hasWindow()) << app.log();
  EXPECT_TRUE(waitFor([&] { return app.state("viewport") == std::string("fast=0 samples=4"); },
                      std::chrono::seconds(30)))
      << app.state("viewport").value_or("no state");
  EXPECT_EQ(app.log().find("draws in software"), std::string::npos) << "a choice made is not announced";
}

}  // namespace
