// ui::ChordGuard: a press and a modifier's release after it never reach the
// same frame, so a quick chord is still a chord in a slow frame. The whole
// path is held by the GUI tests: test_editor_disk.cpp sends xdotool's
// instant Ctrl+Home (Ctrl let go before Home) and waits for line 1, which
// failed every time without the guard in a 1600x1000 window.
#include <gtest/gtest.h>

#include "ui/chord_guard.h"

namespace {

using ps::ui::ChordGuard;
using ps::ui::chordCut;

ImGuiInputEvent key(ImGuiKey k, bool down) {
  ImGuiInputEvent e;
  e.Type = ImGuiInputEventType_Key;
  e.Source = ImGuiInputSource_Keyboard;
  e.Key.Key = k;
  e.Key.Down = down;
  e.Key.AnalogValue = down ? 1.0f : 0.0f;
  return e;
}

ImVector<ImGuiInputEvent> queueOf(std::initializer_list<ImGuiInputEvent> events) {
  ImVector<ImGuiInputEvent> q;
  for (const auto& e : events) q.push_back(e);
  return q;
}

TEST(ChordCut, CutsBeforeAModifierReleasedAfterAPress) {
  const auto q = queueOf({key(ImGuiMod_Ctrl, true), key(ImGuiKey_LeftCtrl, true), key(ImGuiKey_S, true),
                          key(ImGuiMod_Ctrl, false), key(ImGuiKey_LeftCtrl, false), key(ImGuiKey_S, false)});
  EXPECT_EQ(chordCut(q), 3);
}

TEST(ChordCut, NothingToCut) {
  // A modifier alone, keys without modifiers, a release before any press.
  EXPECT_EQ(chordCut(queueOf({key(ImGuiMod_Shift, true), key(ImGuiMod_Shift, false)})), 2);
  EXPECT_EQ(chordCut(queueOf({key(ImGuiKey_A, true), key(ImGuiKey_A, false), key(ImGuiKey_B, true)})), 3);
  EXPECT_EQ(chordCut(queueOf({key(ImGuiMod_Ctrl, false), key(ImGuiKey_S, true)})), 2);
  EXPECT_EQ(chordCut(ImVector<ImGuiInputEvent>()), 0);
}

TEST(ChordCut, AMouseButtonCountsAsAPress) {
  ImGuiInputEvent click;
  click.Type = ImGuiInputEventType_MouseButton;
  click.MouseButton.Button = 0;
  click.MouseButton.Down = true;
  EXPECT_EQ(chordCut(queueOf({key(ImGuiMod_Ctrl, true), click, key(ImGuiMod_Ctrl, false)})), 2);
}

TEST(ChordGuard, HeldEventsGoBackBehindImGuisLeftOvers) {
  ChordGuard guard;
  auto q = queueOf({key(ImGuiMod_Ctrl, true), key(ImGuiKey_S, true), key(ImGuiMod_Ctrl, false), key(ImGuiKey_S, false)});
  guard.beforeNewFrame(q);
  ASSERT_EQ(q.Size, 2) << "NewFrame sees Ctrl down and S down only";
  // ImGui took the first event and left the second for its next frame.
  q.erase(q.begin());
  guard.afterNewFrame(q);
  ASSERT_EQ(q.Size, 3);
  EXPECT_EQ(q[0].Key.Key, ImGuiKey_S);
  EXPECT_TRUE(q[0].Key.Down);
  EXPECT_EQ(q[1].Key.Key, ImGuiMod_Ctrl);
  EXPECT_FALSE(q[1].Key.Down);
  EXPECT_EQ(q[2].Key.Key, ImGuiKey_S);
  EXPECT_FALSE(q[2].Key.Down);
  // The next frame: S down again first, so the release waits once more.
  guard.beforeNewFrame(q);
  EXPECT_EQ(q.Size, 1);
  guard.afterNewFrame(q);
  EXPECT_EQ(q.Size, 3);
}

}  // namespace
