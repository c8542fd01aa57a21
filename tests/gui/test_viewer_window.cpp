// The handout's controls in the real window: it starts on the default scene,
// t then s writes a screenshot of the teapot, r restores the first view.
// Screenshots are compared with the headless renderer's images of the same
// scene, which go through the same render code on EGL.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <string>

#include "gui_test.h"
#include "io/image_io.h"

namespace fs = std::filesystem;
using ps::test::GuiSession;

namespace {

struct Difference {
  double meanAbs = 0.0;      // over RGB, in [0,1]
  double fractionOff = 1.0;  // pixels where some channel differs by > 0.1
};

Difference compare(const ps::Image& a, const ps::Image& b) {
  Difference d;
  if (a.width != b.width || a.height != b.height) return d;
  double sum = 0.0;
  std::size_t off = 0;
  for (int y = 0; y < a.height; ++y) {
    for (int x = 0; x < a.width; ++x) {
      double worst = 0.0;
      for (int c = 0; c < 3; ++c) {
        const double diff = std::abs(double(a.at(x, y)[c]) - double(b.at(x, y)[c]));
        sum += diff;
        worst = std::max(worst, diff);
      }
      if (worst > 0.1) ++off;
    }
  }
  const double pixels = double(a.width) * a.height;
  d.meanAbs = sum / (3.0 * pixels);
  d.fractionOff = double(off) / pixels;
  return d;
}

ps::Image load(const fs::path& p) {
  auto image = ps::io::loadImage(p);
  EXPECT_TRUE(image.ok()) << (image.ok() ? "" : image.error());
  return image.ok() ? std::move(*image) : ps::Image{};
}

// JPEG at the program's quality and llvmpipe's GLX and EGL paths leave small
// differences; a different view differs in a large share of pixels.
void expectSameView(const fs::path& shot, const fs::path& reference) {
  const auto a = load(shot);
  const auto b = load(reference);
  ASSERT_EQ(a.width, b.width) << shot;
  ASSERT_EQ(a.height, b.height) << shot;
  const Difference d = compare(a, b);
  EXPECT_LT(d.meanAbs, 0.01) << shot << " vs " << reference;
  EXPECT_LT(d.fractionOff, 0.01) << shot << " vs " << reference;
}

void expectDifferentView(const fs::path& shotA, const fs::path& shotB) {
  const Difference d = compare(load(shotA), load(shotB));
  EXPECT_GT(d.fractionOff, 0.02) << shotA << " and " << shotB << " look the same";
}

class ViewerWindow : public ::testing::Test {
 protected:
  void SetUp() override {
    PS_REQUIRE_GUI();
    dir_ = fs::temp_directory_path() / ("ps-gui-" + std::to_string(::getpid()));
    fs::remove_all(dir_);
    fs::create_directories(dir_);
  }
  void TearDown() override {
    std::error_code ec;
    if (!HasFailure()) fs::remove_all(dir_, ec);
  }

  void renderReference(const std::string& mesh, const fs::path& out) {
    const std::string cmd = std::string("cd '") + dir_.string() + "' && '" + PS_BINARY + "' render --mesh " + mesh +
                            " --size 1024x768 --out '" + out.string() + "'";
    ASSERT_EQ(std::system(cmd.c_str()), 0) << cmd;
  }

  fs::path dir_;
};

TEST_F(ViewerWindow, StartsOnDefaultsTogglesTeapotAndResets) {
  renderReference("plane", dir_ / "ref_plane.png");
  renderReference("teapot", dir_ / "ref_teapot.png");

  GuiSession app(dir_, {});
  ASSERT_TRUE(app.hasWindow()) << "no window appeared; program log:\n" << app.log();

  ASSERT_TRUE(app.screenshot(dir_ / "start.jpg")) << app.log();
  expectSameView(dir_ / "start.jpg", dir_ / "ref_plane.png");

  app.key("t");
  ASSERT_TRUE(app.screenshot(dir_ / "teapot.jpg")) << app.log();
  expectSameView(dir_ / "teapot.jpg", dir_ / "ref_teapot.png");
  expectDifferentView(dir_ / "start.jpg", dir_ / "teapot.jpg");

  // Rotate with the left button, zoom with the right, pan with an arrow key.
  app.drag(1, 400, 400, 600, 450);
  app.drag(3, 512, 300, 512, 380);
  app.key("Right");
  ASSERT_TRUE(app.screenshot(dir_ / "moved.jpg")) << app.log();
  expectDifferentView(dir_ / "teapot.jpg", dir_ / "moved.jpg");

  app.key("r");
  ASSERT_TRUE(app.screenshot(dir_ / "reset.jpg")) << app.log();
  expectSameView(dir_ / "reset.jpg", dir_ / "ref_teapot.png");

  app.key("t");
  ASSERT_TRUE(app.screenshot(dir_ / "back.jpg")) << app.log();
  expectSameView(dir_ / "back.jpg", dir_ / "ref_plane.png");
}

}  // namespace
