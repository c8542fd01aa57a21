// The contract's `mouse` (render/shader_mouse.h) as Shadertoy's iMouse, and
// the window-to-target mapping the viewport feeds it with (ui/viewport_panel.h).
#include <gtest/gtest.h>

#include "render/shader_mouse.h"
#include "ui/viewport_panel.h"

namespace {

using ps::render::ShaderMouse;

TEST(ShaderMouse, IsZeroBeforeAnyPress) {
  ShaderMouse m;
  m.move({5.0f, 6.0f});  // the cursor alone does nothing
  EXPECT_EQ(m.value(), glm::vec4(0.0f));
  EXPECT_FALSE(m.held());
}

TEST(ShaderMouse, FollowsTheCursorWhileHeldAndKeepsWhereItWasPressed) {
  ShaderMouse m;
  m.press({10.0f, 20.0f});
  EXPECT_TRUE(m.held());
  EXPECT_EQ(m.value(), glm::vec4(10.0f, 20.0f, 10.0f, 20.0f));
  m.move({30.0f, 25.0f});
  EXPECT_EQ(m.value(), glm::vec4(30.0f, 25.0f, 10.0f, 20.0f));
}

TEST(ShaderMouse, ReleaseNegatesThePressAndFreezesThePosition) {
  ShaderMouse m;
  m.press({10.0f, 20.0f});
  m.move({30.0f, 25.0f});
  m.release();
  EXPECT_FALSE(m.held());
  EXPECT_EQ(m.value(), glm::vec4(30.0f, 25.0f, -10.0f, -20.0f));
  m.move({99.0f, 99.0f});
  EXPECT_EQ(m.value(), glm::vec4(30.0f, 25.0f, -10.0f, -20.0f));
  // A new press starts over.
  m.press({1.0f, 2.0f});
  EXPECT_EQ(m.value(), glm::vec4(1.0f, 2.0f, 1.0f, 2.0f));
}

TEST(ViewportTargetPixel, MapsTheImageRectOntoTheTargetFromItsBottomLeft) {
  ps::ui::ViewportFrame f;
  f.minX = 100.0f;
  f.minY = 50.0f;
  f.maxX = 300.0f;  // 200 points wide, shown at 400 pixels: a scale of 2
  f.maxY = 150.0f;
  f.pixelWidth = 400;
  f.pixelHeight = 200;
  EXPECT_EQ(ps::ui::targetPixel(f, 100.0, 150.0), glm::vec2(0.0f, 0.0f));      // bottom-left corner
  EXPECT_EQ(ps::ui::targetPixel(f, 300.0, 50.0), glm::vec2(400.0f, 200.0f));   // top-right corner
  EXPECT_EQ(ps::ui::targetPixel(f, 150.0, 125.0), glm::vec2(100.0f, 50.0f));
  ps::ui::ViewportFrame empty;
  EXPECT_EQ(ps::ui::targetPixel(empty, 10.0, 10.0), glm::vec2(0.0f, 0.0f));
}

}  // namespace
