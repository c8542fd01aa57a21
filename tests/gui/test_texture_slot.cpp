// A shader's own sampler2D in the real window: its texture slot in the
// Uniforms panel takes an image through Open... and the Open dialog, the
// viewport then shows the image's four texels in their quadrants, a
// rewrite of the file on disk shows by itself, and Clear leaves black; a
// --set naming a missing image is a warning and the session goes on.
//
// With PS_CAPTURE_DIR set, the captures are copied there, to look at.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <string>

#include <glm/vec3.hpp>

#include "gui_test.h"
#include "image_helpers.h"
#include "io/image_io.h"

namespace fs = std::filesystem;
using ps::test::GuiSession;
using ps::test::waitFor;

namespace {

const char* const kShader = R"glsl(#version 330 core
uniform vec2 resolution;
uniform sampler2D wood;  // @filter(nearest)
out vec4 fragColor;
void main() { fragColor = vec4(texture(wood, gl_FragCoord.xy / resolution).rgb, 1.0); }
)glsl";

// Top row first: red, green over blue, white.
ps::Image fourTexels(bool swapped) {
  ps::Image image(2, 2, 3);
  image.pixels = {1, 0, 0, 0, 1, 0, 0, 0, 1, 1, 1, 1};
  if (swapped) image.pixels = {0, 0, 1, 1, 1, 1, 1, 0, 0, 0, 1, 0};  // the rows exchanged
  return image;
}

class TextureSlotWindow : public ::testing::Test {
 protected:
  void SetUp() override {
    PS_REQUIRE_GUI();
    dir_ = fs::temp_directory_path() / ("ps-gui-texture-" + std::to_string(::getpid()));
    fs::remove_all(dir_);
    fs::create_directories(dir_);
    std::ofstream(dir_ / "wood.frag") << kShader;
    ASSERT_TRUE(ps::io::writeImage(dir_ / "four.png", fourTexels(false)));
  }
  void TearDown() override {
    std::error_code ec;
    if (!HasFailure()) fs::remove_all(dir_, ec);
  }
  // The viewport's colour a quarter of the way in from a corner.
  static glm::vec3 at(const ps::Image& shot, const ps::test::ScreenRect& v, bool right, bool bottom) {
    const int x = int(right ? v.x1 - 0.25f * (v.x1 - v.x0) : v.x0 + 0.25f * (v.x1 - v.x0));
    const int y = int(bottom ? v.y1 - 0.25f * (v.y1 - v.y0) : v.y0 + 0.3f * (v.y1 - v.y0));
    const float* p = shot.at(x, y);
    return {p[0], p[1], p[2]};
  }
  // Captures until the viewport's bottom-left quarter is `rgb`.
  bool waitForBottomLeft(GuiSession& app, const ps::test::ScreenRect& v, glm::vec3 rgb, const std::string& name,
                         ps::Image& shot) {
    const fs::path png = dir_ / (name + ".png");
    const bool seen = waitFor(
        [&] {
          if (!app.capture(png)) return false;
          auto image = ps::io::loadImage(png);
          if (!image) return false;
          shot = std::move(*image);
          const glm::vec3 c = at(shot, v, false, true);
          return std::abs(c.r - rgb.r) < 0.1f && std::abs(c.g - rgb.g) < 0.1f && std::abs(c.b - rgb.b) < 0.1f;
        },
        std::chrono::seconds(20));
    ps::test::keepCapture(png, "texture_slot_");
    return seen;
  }
  fs::path dir_;
};

TEST_F(TextureSlotWindow, OpenBindsAnImageARewriteReloadsItAndClearLeavesBlack) {
  GuiSession app(dir_, {(dir_ / "wood.frag").string()});
  ASSERT_TRUE(app.hasWindow()) << app.log();
  const auto state = [&] { return app.state("texture wood").value_or("(none)"); };
  ASSERT_TRUE(waitFor([&] { return state().find("file= ") == 0; }, std::chrono::seconds(20))) << state();

  ASSERT_TRUE(app.clickItem("Open...", "Uniforms")) << app.log();
  ASSERT_TRUE(app.clickItem("four.png")) << "the Open dialog does not list four.png\n" << app.log();
  ASSERT_TRUE(app.clickItem("Open", "Open file")) << app.log();
  ASSERT_TRUE(waitFor([&] { return state().find("file=four.png ") == 0; }, std::chrono::seconds(20))) << state();

  std::optional<ps::test::ScreenRect> viewport;
  ASSERT_TRUE(waitFor([&] { return (viewport = app.findWindow("Viewport")).has_value(); }, std::chrono::seconds(20)));
  ps::Image shot;
  ASSERT_TRUE(waitForBottomLeft(app, *viewport, {0, 0, 1}, "bound", shot)) << "the bottom left is not the blue texel";
  const glm::vec3 topLeft = at(shot, *viewport, false, false), topRight = at(shot, *viewport, true, false);
  const glm::vec3 bottomRight = at(shot, *viewport, true, true);
  EXPECT_GT(topLeft.r, 0.9f);
  EXPECT_LT(topLeft.g + topLeft.b, 0.1f);
  EXPECT_GT(topRight.g, 0.9f);
  EXPECT_LT(topRight.r + topRight.b, 0.1f);
  EXPECT_GT(bottomRight.r + bottomRight.g + bottomRight.b, 2.7f);
  const auto thumbnail = app.findItem("Open...", "Uniforms");
  EXPECT_TRUE(thumbnail.has_value());

  // Written elsewhere and renamed over it, as image editors save.
  ASSERT_TRUE(ps::io::writeImage(dir_ / "next.png", fourTexels(true)));
  fs::rename(dir_ / "next.png", dir_ / "four.png");
  EXPECT_TRUE(waitForBottomLeft(app, *viewport, {1, 0, 0}, "reloaded", shot)) << "the rewritten image did not show";

  ASSERT_TRUE(app.clickItem("Clear", "Uniforms")) << app.log();
  ASSERT_TRUE(waitFor([&] { return state().find("file= ") == 0; }, std::chrono::seconds(20))) << state();
  EXPECT_TRUE(waitForBottomLeft(app, *viewport, {0, 0, 0}, "cleared", shot)) << "a cleared slot reads black";
}

TEST_F(TextureSlotWindow, ASetNamingAMissingImageIsAWarningAndTheSessionGoesOn) {
  GuiSession app(dir_, {(dir_ / "wood.frag").string(), "--set", "wood=" + (dir_ / "none.png").string()});
  ASSERT_TRUE(app.hasWindow()) << app.log();
  ASSERT_TRUE(waitFor([&] { return app.findItem("Open...", "Uniforms").has_value(); }, std::chrono::seconds(20)));
  EXPECT_NE(app.log().find("warning: --set wood=" + (dir_ / "none.png").string() + ": wood: cannot read"),
            std::string::npos)
      << app.log();
  // The panels are laid out once the viewport shows the slot's black.
  std::optional<ps::test::ScreenRect> viewport;
  ASSERT_TRUE(waitFor([&] { return (viewport = app.findWindow("Viewport")).has_value(); }, std::chrono::seconds(20)));
  ps::Image shot;
  EXPECT_TRUE(waitForBottomLeft(app, *viewport, {0, 0, 0}, "warning", shot)) << "the unbound slot does not read black";
  // Still a session: an image bound afterwards shows.
  ASSERT_TRUE(app.clickItem("Open...", "Uniforms")) << app.log();
  ASSERT_TRUE(app.clickItem("four.png")) << app.log();
  ASSERT_TRUE(app.clickItem("Open", "Open file")) << app.log();
  ASSERT_TRUE(waitFor([&] { return app.state("texture wood").value_or("").find("file=four.png error=0") != std::string::npos ||
                                   app.state("texture wood").value_or("").find("file=four.png ") == 0; },
                      std::chrono::seconds(20)))
      << app.state("texture wood").value_or("(none)");
}

}  // namespace
