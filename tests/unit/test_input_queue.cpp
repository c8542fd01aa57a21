// The UI's input queue (platform/input_queue.h): each frame gets events in
// order, up to the first that would change what an earlier one of the same
// frame meant; nothing is dropped or reordered.
#include <gtest/gtest.h>

#include <vector>

#include "platform/input_queue.h"

namespace {

using ps::platform::InputEvent;
using ps::platform::InputQueue;
using ps::platform::Modifiers;
using Type = InputEvent::Type;

constexpr int kS = 83, kA = 65, kCtrl = 341;

InputEvent key(int code, bool down, Modifiers mods = {}) {
  return {Type::Key, code, down, code == kCtrl, mods, 0.0f, 0.0f};
}
InputEvent character(int c) { return {Type::Char, c, false, false, {}, 0.0f, 0.0f}; }
InputEvent button(int b, bool down) { return {Type::MouseButton, b, down, false, {}, 0.0f, 0.0f}; }
InputEvent pointer(float x, float y) { return {Type::MousePos, 0, false, false, {}, x, y}; }
InputEvent wheel(float y) { return {Type::Wheel, 0, false, false, {}, 0.0f, y}; }
InputEvent focus(bool gained) { return {Type::Focus, 0, gained, false, {}, 0.0f, 0.0f}; }

std::vector<std::vector<InputEvent>> frames(InputQueue& q) {
  std::vector<std::vector<InputEvent>> out;
  while (!q.empty()) out.push_back(q.takeFrame());
  return out;
}

InputQueue queueOf(const std::vector<InputEvent>& events) {
  InputQueue q;
  for (const auto& e : events) q.push(e);
  return q;
}

TEST(InputQueue, ATapOfOneKeyTakesTwoFramesWithItsCharacterInTheFirst) {
  InputQueue q = queueOf({key(kA, true), character('a'), key(kA, false)});
  const auto f = frames(q);
  ASSERT_EQ(f.size(), 2u);
  EXPECT_EQ(f[0], (std::vector<InputEvent>{key(kA, true), character('a')}));
  EXPECT_EQ(f[1], (std::vector<InputEvent>{key(kA, false)}));
}

TEST(InputQueue, FastTypingKeepsEveryEventInOrderAtAboutAFramePerKey) {
  std::vector<InputEvent> typed;
  for (int i = 0; i < 200; ++i) {
    const int code = kA + i % 26;
    typed.push_back(key(code, true));
    typed.push_back(character('a' + i % 26));
    typed.push_back(key(code, false));
  }
  InputQueue q = queueOf(typed);
  const auto f = frames(q);
  std::vector<InputEvent> joined;
  for (const auto& frame : f) joined.insert(joined.end(), frame.begin(), frame.end());
  EXPECT_EQ(joined, typed);
  // One key's release and the next key's press share a frame.
  EXPECT_EQ(f.size(), 201u);
}

TEST(InputQueue, AKeyPressedAfterATypedCharacterWaitsForTheNextFrame) {
  constexpr int kBackspace = 259;
  // Rolled over: A down, Backspace down before A is let go.
  InputQueue q = queueOf({key(kA, true), character('a'), key(kBackspace, true), key(kA, false)});
  const auto f = frames(q);
  ASSERT_EQ(f.size(), 2u);
  EXPECT_EQ(f[0], (std::vector<InputEvent>{key(kA, true), character('a')}));
  EXPECT_EQ(f[1], (std::vector<InputEvent>{key(kBackspace, true), key(kA, false)}));
}

TEST(InputQueue, ACtrlReleasedBeforeItsKeyWaitsForTheNextFrame) {
  const Modifiers ctrl{true, false, false, false};
  // xdotool's order for ctrl+s: Ctrl down, S down, Ctrl up, S up.
  InputQueue q = queueOf({key(kCtrl, true, ctrl), key(kS, true, ctrl), key(kCtrl, false), key(kS, false)});
  const auto f = frames(q);
  ASSERT_EQ(f.size(), 2u);
  EXPECT_EQ(f[0], (std::vector<InputEvent>{key(kCtrl, true, ctrl), key(kS, true, ctrl)}));
  EXPECT_EQ(f[1], (std::vector<InputEvent>{key(kCtrl, false), key(kS, false)}));
}

TEST(InputQueue, AModifierPressedAfterAKeyDoesNotJoinItsFrame) {
  const Modifiers ctrl{true, false, false, false};
  InputQueue q = queueOf({key(kS, true), key(kCtrl, true, ctrl)});
  const auto f = frames(q);
  ASSERT_EQ(f.size(), 2u);
  EXPECT_EQ(f[0].size(), 1u);
  // Two modifiers together, before any key, are one frame.
  InputQueue both = queueOf({key(kCtrl, true, ctrl), key(344, true, ctrl)});
  EXPECT_EQ(frames(both).size(), 1u);
}

TEST(InputQueue, AClickLandsWhereThePointerWasAndADoubleClickTakesFourFrames) {
  // xdotool's drag: a press, moves, a release, each a frame of its own.
  InputQueue q = queueOf({pointer(10, 20), button(0, true), pointer(20, 30), pointer(30, 40), button(0, false)});
  const auto f = frames(q);
  ASSERT_EQ(f.size(), 4u);
  EXPECT_EQ(f[1], (std::vector<InputEvent>{button(0, true)}));
  EXPECT_EQ(f[2], (std::vector<InputEvent>{pointer(20, 30), pointer(30, 40)}));
  EXPECT_EQ(f[3], (std::vector<InputEvent>{button(0, false)}));

  InputQueue dbl = queueOf({button(0, true), button(0, false), button(0, true), button(0, false)});
  EXPECT_EQ(frames(dbl).size(), 4u);
  // Two buttons at once are one frame.
  InputQueue chord = queueOf({button(0, true), button(1, true)});
  EXPECT_EQ(frames(chord).size(), 1u);
}

TEST(InputQueue, MovesGoTogetherUntilTheWheelTurns) {
  InputQueue q = queueOf({pointer(1, 1), pointer(2, 2), wheel(1.0f), wheel(-1.0f), pointer(3, 3)});
  const auto f = frames(q);
  ASSERT_EQ(f.size(), 2u);
  EXPECT_EQ(f[0].size(), 4u);
  EXPECT_EQ(f[1], (std::vector<InputEvent>{pointer(3, 3)}));
}

// xdotool's windowfocus, as a program starts: the focus goes and comes
// back, and the pointer moves in. The viewer reads the pointer in the frame
// the next key is in, so none of it may wait.
TEST(InputQueue, AFocusLostAndRegainedGoesWithTheEventsAroundIt) {
  InputQueue q = queueOf({pointer(512, 384), focus(false), focus(true), pointer(512, 384), key(kS, true),
                          character('s'), key(kS, false)});
  const auto f = frames(q);
  ASSERT_EQ(f.size(), 2u);
  EXPECT_EQ(f[0].size(), 6u);
}

TEST(InputQueue, AnEmptyQueueGivesAnEmptyFrame) {
  InputQueue q;
  EXPECT_TRUE(q.takeFrame().empty());
  EXPECT_TRUE(q.empty());
}

}  // namespace
