// A course shader (#version 120, fixed-function state) in the real window:
// it draws what `render` draws on the compatibility-profile context, the
// Uniforms panel shows the light and material it reads as widgets, and a
// change there changes the picture. A shader of the contract has no such
// section.
#include <gtest/gtest.h>
#include <unistd.h>

#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <string>
#include <thread>

#include "gui_test.h"
#include "image_helpers.h"
#include "io/image_io.h"

namespace fs = std::filesystem;
using ps::test::GuiSession;
using ps::test::waitFor;

namespace {

class CourseWindow : public ::testing::Test {
 protected:
  void SetUp() override {
    PS_REQUIRE_GUI();
    dir_ = fs::temp_directory_path() / ("ps-gui-course-" + std::to_string(::getpid()));
    fs::remove_all(dir_);
    fs::create_directories(dir_);
  }
  void TearDown() override {
    std::error_code ec;
    if (!HasFailure()) fs::remove_all(dir_, ec);
  }
  static std::string shader(const char* name) { return (fs::path(PS_SOURCE_DIR) / "shaders" / name).string(); }
  fs::path dir_;
};

TEST_F(CourseWindow, DrawsAsRenderDoesAndItsLightAndMaterialAreWidgets) {
  const std::string render = "cd '" + dir_.string() + "' && '" + PS_BINARY + "' render --mesh teapot '" +
                             shader("course/phong120.vert") + "' '" + shader("course/phong120.frag") +
                             "' --size 1024x768 --out ref.png";
  ASSERT_EQ(std::system(render.c_str()), 0) << render;
  GuiSession app(dir_, {"--mesh", "teapot", shader("course/phong120.vert"), shader("course/phong120.frag")});
  ASSERT_TRUE(app.hasWindow()) << app.log();
  ASSERT_TRUE(waitFor([&] { return app.findItem("shininess", "Uniforms").has_value(); }, std::chrono::seconds(30)))
      << "no Fixed-function state widgets; log:\n" << app.log();
  EXPECT_TRUE(app.findItem("Fixed-function state", "Uniforms").has_value());
  ASSERT_TRUE(app.screenshot(dir_ / "before.jpg")) << app.log();
  const ps::Image before = ps::test::loadPicture(dir_ / "before.jpg");
  EXPECT_LT(ps::test::meanDifference(before, ps::test::loadPicture(dir_ / "ref.png")), 0.01) << "the window does not draw what render draws";

  // The shininess slider's far left: 0, so every lit point is as bright as
  // the highlight.
  ASSERT_TRUE(app.clickItem("shininess", "Uniforms")) << app.log();
  const auto slider = app.findItem("shininess", "Uniforms");
  ASSERT_TRUE(slider.has_value());
  const int x = int(slider->x0) + 2, y = slider->centreY();
  app.moveMouse(x, y);
  std::this_thread::sleep_for(std::chrono::milliseconds(300));
  app.drag(1, x, y, x, y);
  // `s` is the viewport's key: the pointer goes back over it.
  const auto viewport = app.findWindow("Viewport");
  ASSERT_TRUE(viewport.has_value());
  app.moveMouse(viewport->centreX(), viewport->centreY());
  std::this_thread::sleep_for(std::chrono::milliseconds(300));
  double difference = 0.0;
  ASSERT_TRUE(waitFor(
      [&] {
        if (!app.screenshot(dir_ / "after.jpg")) return false;
        difference = ps::test::meanDifference(ps::test::loadPicture(dir_ / "after.jpg"), before);
        return difference > 0.01;
      },
      std::chrono::seconds(30)))
      << "the picture did not follow the slider (mean difference " << difference << "); log:\n" << app.log();
}

TEST_F(CourseWindow, AContractShaderHasNoFixedFunctionSection) {
  GuiSession app(dir_, {shader("default.vert"), shader("phong.frag")});
  ASSERT_TRUE(app.hasWindow()) << app.log();
  // Its own Material group shows once the panel is drawn; the section never does.
  ASSERT_TRUE(waitFor([&] { return app.findItem("Material", "Uniforms").has_value(); }, std::chrono::seconds(30)))
      << app.log();
  EXPECT_FALSE(app.findItem("Fixed-function state", "Uniforms").has_value());
}

}  // namespace
