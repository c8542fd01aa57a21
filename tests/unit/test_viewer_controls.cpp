#include "ui/viewer_controls.h"

#include <gtest/gtest.h>

#include <cmath>
#include <map>
#include <string>

#include "cli/window_help.h"

#include <glm/geometric.hpp>

namespace {

using ps::platform::Key;
using ps::platform::MouseButton;
using ps::render::CameraPose;
using ps::render::OrbitCamera;
using ps::ui::ViewerAction;
using ps::ui::ViewerControls;

// A pose away from every limit, so small changes in any direction show.
const CameraPose kHome{glm::vec3(0.0f), 3.0f, 0.2f, 0.3f};

void expectPoseEq(const CameraPose& actual, const CameraPose& expected) {
  EXPECT_EQ(actual.target, expected.target);
  EXPECT_EQ(actual.distance, expected.distance);
  EXPECT_EQ(actual.yaw, expected.yaw);
  EXPECT_EQ(actual.pitch, expected.pitch);
}

void expectVecNear(const glm::vec3& actual, const glm::vec3& expected, float tolerance) {
  EXPECT_NEAR(actual.x, expected.x, tolerance);
  EXPECT_NEAR(actual.y, expected.y, tolerance);
  EXPECT_NEAR(actual.z, expected.z, tolerance);
}

class ViewerControlsTest : public ::testing::Test {
 protected:
  OrbitCamera camera{kHome};
  ViewerControls controls{camera};
};

TEST_F(ViewerControlsTest, LeftDragChangesYawAndPitchAndAsksForARedraw) {
  EXPECT_EQ(controls.mouseButton(MouseButton::Left, true, 100.0, 100.0), ViewerAction::None);
  EXPECT_EQ(controls.cursor(120.0, 110.0), ViewerAction::Redraw);
  const float dx = 20.0f, dy = 10.0f;
  EXPECT_NEAR(camera.pose().yaw, kHome.yaw - dx * ViewerControls::kRadiansPerPoint, 1e-6f);
  EXPECT_NEAR(camera.pose().pitch, kHome.pitch + dy * ViewerControls::kRadiansPerPoint, 1e-6f);
  EXPECT_EQ(camera.pose().distance, kHome.distance);
  EXPECT_EQ(camera.pose().target, kHome.target);
}

TEST_F(ViewerControlsTest, LeftDragMeasuresFromThePreviousEvent) {
  controls.mouseButton(MouseButton::Left, true, 0.0, 0.0);
  controls.cursor(10.0, 0.0);
  controls.cursor(30.0, 0.0);
  // Two steps of 10 and 20 points: 30 in all, not 10 + 30.
  EXPECT_NEAR(camera.pose().yaw, kHome.yaw - 30.0f * ViewerControls::kRadiansPerPoint, 1e-6f);
  EXPECT_NEAR(camera.pose().pitch, kHome.pitch, 1e-6f);
}

TEST_F(ViewerControlsTest, PressStartsTheDragWhereTheButtonWentDown) {
  // The cursor wanders far with no button held; the drag must not jump.
  controls.cursor(900.0, 700.0);
  controls.mouseButton(MouseButton::Left, true, 50.0, 50.0);
  controls.cursor(55.0, 50.0);
  EXPECT_NEAR(camera.pose().yaw, kHome.yaw - 5.0f * ViewerControls::kRadiansPerPoint, 1e-6f);
}

TEST_F(ViewerControlsTest, RightDragChangesOnlyTheDistance) {
  EXPECT_EQ(controls.mouseButton(MouseButton::Right, true, 10.0, 10.0), ViewerAction::None);
  EXPECT_EQ(controls.cursor(40.0, 60.0), ViewerAction::Redraw);  // 50 points down moves away
  EXPECT_NEAR(camera.pose().distance, kHome.distance * std::exp(50.0f * ViewerControls::kZoomPerPoint), 1e-4f);
  EXPECT_GT(camera.pose().distance, kHome.distance);
  EXPECT_EQ(camera.pose().yaw, kHome.yaw);
  EXPECT_EQ(camera.pose().pitch, kHome.pitch);
  EXPECT_EQ(camera.pose().target, kHome.target);

  EXPECT_EQ(controls.cursor(40.0, -40.0), ViewerAction::Redraw);  // then 100 points up comes closer
  EXPECT_NEAR(camera.pose().distance, kHome.distance * std::exp(-50.0f * ViewerControls::kZoomPerPoint), 1e-4f);
  EXPECT_LT(camera.pose().distance, kHome.distance);
}

TEST_F(ViewerControlsTest, RightDragSidewaysDoesNotZoom) {
  controls.mouseButton(MouseButton::Right, true, 10.0, 10.0);
  controls.cursor(200.0, 10.0);
  EXPECT_FLOAT_EQ(camera.pose().distance, kHome.distance);
  EXPECT_EQ(camera.pose().yaw, kHome.yaw);
}

TEST_F(ViewerControlsTest, ZoomDragStaysWithinTheCameraLimits) {
  controls.mouseButton(MouseButton::Right, true, 0.0, 0.0);
  controls.cursor(0.0, 1000.0);  // e^10 times further
  EXPECT_FLOAT_EQ(camera.pose().distance, OrbitCamera::kMaxDistance);
  controls.cursor(0.0, -1000.0);  // e^-20 times closer
  EXPECT_FLOAT_EQ(camera.pose().distance, OrbitCamera::kMinDistance);
}

TEST_F(ViewerControlsTest, ReleasingTheButtonEndsTheDrag) {
  controls.mouseButton(MouseButton::Left, true, 0.0, 0.0);
  controls.cursor(10.0, 10.0);
  const CameraPose afterDrag = camera.pose();
  EXPECT_EQ(controls.mouseButton(MouseButton::Left, false, 10.0, 10.0), ViewerAction::None);
  EXPECT_EQ(controls.cursor(80.0, 90.0), ViewerAction::None);
  expectPoseEq(camera.pose(), afterDrag);

  controls.mouseButton(MouseButton::Right, true, 80.0, 90.0);
  controls.mouseButton(MouseButton::Right, false, 80.0, 90.0);
  EXPECT_EQ(controls.cursor(80.0, 300.0), ViewerAction::None);
  expectPoseEq(camera.pose(), afterDrag);
}

TEST_F(ViewerControlsTest, CursorMotionWithoutAButtonDoesNothing) {
  EXPECT_EQ(controls.cursor(10.0, 10.0), ViewerAction::None);
  EXPECT_EQ(controls.cursor(500.0, -300.0), ViewerAction::None);
  expectPoseEq(camera.pose(), kHome);
}

TEST_F(ViewerControlsTest, MiddleDragDoesNothing) {
  EXPECT_EQ(controls.mouseButton(MouseButton::Middle, true, 0.0, 0.0), ViewerAction::None);
  EXPECT_EQ(controls.cursor(50.0, 50.0), ViewerAction::None);
  expectPoseEq(camera.pose(), kHome);
}

TEST_F(ViewerControlsTest, ArrowKeysPanAlongTheViewPlane) {
  const float step = ViewerControls::kPanStep * kHome.distance;
  const glm::vec3 right = camera.right(), up = camera.up(), forward = camera.forward();

  EXPECT_EQ(controls.key(Key::Right, true), ViewerAction::Redraw);
  expectVecNear(camera.pose().target, kHome.target + step * right, 1e-6f);
  EXPECT_EQ(controls.key(Key::Left, true), ViewerAction::Redraw);
  expectVecNear(camera.pose().target, kHome.target, 1e-6f);

  EXPECT_EQ(controls.key(Key::Up, true), ViewerAction::Redraw);
  expectVecNear(camera.pose().target, kHome.target + step * up, 1e-6f);
  EXPECT_EQ(controls.key(Key::Down, true), ViewerAction::Redraw);
  EXPECT_EQ(controls.key(Key::Down, true), ViewerAction::Redraw);
  expectVecNear(camera.pose().target, kHome.target - step * up, 1e-6f);

  EXPECT_EQ(controls.key(Key::Left, true), ViewerAction::Redraw);
  expectVecNear(camera.pose().target, kHome.target - step * up - step * right, 1e-6f);

  // Panning slides the camera; it does not turn or zoom it.
  expectVecNear(camera.forward(), forward, 1e-6f);
  EXPECT_EQ(camera.pose().distance, kHome.distance);
  EXPECT_EQ(camera.pose().yaw, kHome.yaw);
  EXPECT_EQ(camera.pose().pitch, kHome.pitch);
}

TEST_F(ViewerControlsTest, PanStepGrowsWithTheDistance) {
  camera.zoom(4.0f);
  const float far = camera.pose().distance;
  controls.key(Key::Right, true);
  EXPECT_NEAR(glm::length(camera.pose().target - kHome.target), ViewerControls::kPanStep * far, 1e-5f);
}

TEST_F(ViewerControlsTest, RResetsTheCamera) {
  controls.mouseButton(MouseButton::Left, true, 0.0, 0.0);
  controls.cursor(40.0, 25.0);
  controls.mouseButton(MouseButton::Left, false, 40.0, 25.0);
  controls.mouseButton(MouseButton::Right, true, 0.0, 0.0);
  controls.cursor(0.0, 30.0);
  controls.mouseButton(MouseButton::Right, false, 0.0, 30.0);
  controls.key(Key::Up, true);
  ASSERT_NE(camera.pose().yaw, kHome.yaw);
  ASSERT_NE(camera.pose().distance, kHome.distance);
  ASSERT_NE(camera.pose().target, kHome.target);

  EXPECT_EQ(controls.key(Key::R, true), ViewerAction::Redraw);
  expectPoseEq(camera.pose(), kHome);
}

TEST_F(ViewerControlsTest, TTogglesTheMeshWithoutMovingTheCamera) {
  EXPECT_EQ(controls.key(Key::T, true), ViewerAction::ToggleMesh);
  expectPoseEq(camera.pose(), kHome);
}

TEST_F(ViewerControlsTest, SAsksForAScreenshotWithoutMovingTheCamera) {
  EXPECT_EQ(controls.key(Key::S, true), ViewerAction::Screenshot);
  expectPoseEq(camera.pose(), kHome);
}

TEST_F(ViewerControlsTest, EscapeQuits) { EXPECT_EQ(controls.key(Key::Escape, true), ViewerAction::Quit); }

TEST_F(ViewerControlsTest, UnknownKeyDoesNothing) {
  EXPECT_EQ(controls.key(Key::Unknown, true), ViewerAction::None);
  expectPoseEq(camera.pose(), kHome);
}

TEST_F(ViewerControlsTest, KeyReleasesDoNothing) {
  camera.orbit(0.5f, 0.1f);  // so that a reset on release would show
  const CameraPose moved = camera.pose();
  for (Key key : {Key::Left, Key::Right, Key::Up, Key::Down, Key::R, Key::T, Key::S, Key::Escape, Key::Unknown}) {
    EXPECT_EQ(controls.key(key, false), ViewerAction::None) << "key " << int(key);
    expectPoseEq(camera.pose(), moved);
  }
}

// --help's footer (cli/window_help.cpp) is written by hand, since cli cannot
// see this layer; every key and button that does something here must be in
// it, and one that does nothing must not.
TEST_F(ViewerControlsTest, HelpFooterListsEveryControlThatActs) {
  const std::string help = ps::cli::windowControlsHelp();
  const auto listed = [&help](const std::string& words) { return help.find(words) != std::string::npos; };
  const std::map<Key, std::string> words{{Key::Left, "arrow keys"}, {Key::Right, "arrow keys"},
                                         {Key::Up, "arrow keys"},   {Key::Down, "arrow keys"},
                                         {Key::R, "\n  r "},        {Key::T, "\n  t "},
                                         {Key::S, "\n  s "},        {Key::Escape, "\n  Esc "}};
  for (int k = int(Key::Unknown); k <= int(Key::Escape); ++k) {
    const Key key = Key(k);
    const bool acts = controls.key(key, true) != ViewerAction::None;
    camera.reset();
    const auto found = words.find(key);
    if (acts) {
      ASSERT_NE(found, words.end()) << "key " << k << " acts but this test does not know its name";
      EXPECT_TRUE(listed(found->second)) << found->second << " is missing from:\n" << help;
    } else {
      EXPECT_EQ(found, words.end()) << "key " << k << " does nothing but the help lists it";
    }
  }
  for (auto [button, name] : {std::pair{MouseButton::Left, "left-drag"}, std::pair{MouseButton::Right, "right-drag"},
                              std::pair{MouseButton::Middle, "middle-drag"}}) {
    controls.mouseButton(button, true, 100.0, 100.0);
    const bool acts = controls.cursor(120.0, 130.0) != ViewerAction::None;
    controls.mouseButton(button, false, 120.0, 130.0);
    EXPECT_EQ(listed(name), acts) << name << (acts ? " acts but is missing from" : " does nothing but is in") << ":\n"
                                  << help;
  }
}

}  // namespace
