// What ImGui sees of queued input (platform/input_queue.h handed over by
// ui/imgui_input.h, with the bridge's key numbers, window/glfw_imgui_keys.h):
// a tap shorter than a frame, a quick chord and a click that moved on, each
// as the user meant it. ImGui 1.86 learns input as state and would lose all
// three without the queue.
#include <gtest/gtest.h>

#include <GLFW/glfw3.h>
#include <imgui.h>

#include <utility>
#include <vector>

#include "platform/glfw_input_event.h"
#include "platform/input_queue.h"
#include "ui/imgui_compat.h"
#include "ui/imgui_input.h"
#include "window/glfw_imgui_keys.h"

namespace {

using ps::platform::InputEvent;

class ImGuiInputTest : public ::testing::Test {
 protected:
  void SetUp() override {
    context_ = ImGui::CreateContext();
    ImGuiIO& io = ImGui::GetIO();
    io.IniFilename = nullptr;
    io.DisplaySize = ImVec2(640.0f, 480.0f);
    io.DeltaTime = 1.0f / 60.0f;
    unsigned char* pixels = nullptr;
    int w = 0, h = 0;
    io.Fonts->GetTexDataAsRGBA32(&pixels, &w, &h);
    ps::window::mapImGuiKeys(io);
  }
  void TearDown() override { ImGui::DestroyContext(context_); }

  void push(const InputEvent& e) {
    InputEvent mine = e;
    if (e.type == InputEvent::Type::Key) mine.code = ps::window::imguiKeyCode(e.code);
    queue_.push(mine);
  }
  // One frame: the queue's next events, then ImGui's NewFrame; check reads
  // what ImGui made of them before the frame ends.
  template <typename Check>
  void frame(Check check, bool wholeQueue = false) {
    std::vector<InputEvent> events;
    if (wholeQueue) {
      while (!queue_.empty())
        for (const auto& e : queue_.takeFrame()) events.push_back(e);
    } else {
      events = queue_.takeFrame();
    }
    ps::ui::applyInputEvents(events);
    ImGui::NewFrame();
    check();
    ImGui::EndFrame();
  }
  // S pressed with Ctrl held, then Ctrl and S let go, in that order.
  void sAndCtrlLetGo() {
    push(ps::platform::glfwKeyEvent(GLFW_KEY_S, true, GLFW_MOD_CONTROL));
    push(ps::platform::glfwKeyEvent(GLFW_KEY_LEFT_CONTROL, false, GLFW_MOD_CONTROL));
    push(ps::platform::glfwKeyEvent(GLFW_KEY_S, false, 0));
  }
  static void expectCtrlS() {
    EXPECT_TRUE(pressed(GLFW_KEY_S));
    EXPECT_TRUE(ImGui::GetIO().KeyCtrl);
  }
  static bool pressed(int glfwKey) { return ImGui::IsKeyPressed(keyOf(glfwKey), false); }
  static bool down(int glfwKey) { return ImGui::IsKeyDown(keyOf(glfwKey)); }

  static int keyOf(int glfwKey) { return ps::window::imguiKeyCode(glfwKey); }

  ps::platform::InputQueue queue_;

 private:
  ImGuiContext* context_ = nullptr;
};

TEST_F(ImGuiInputTest, ATapWithinOneFrameIsAPressThenARelease) {
  push(ps::platform::glfwKeyEvent(GLFW_KEY_A, true, 0));
  push(ps::platform::glfwCharEvent('a'));
  push(ps::platform::glfwKeyEvent(GLFW_KEY_A, false, 0));
  frame([] {
    EXPECT_TRUE(pressed(GLFW_KEY_A));
    ASSERT_EQ(ImGui::GetIO().InputQueueCharacters.Size, 1);
    EXPECT_EQ(ImGui::GetIO().InputQueueCharacters[0], ImWchar('a'));
  });
  frame([] { EXPECT_FALSE(down(GLFW_KEY_A)); });
  EXPECT_TRUE(queue_.empty());
}

TEST_F(ImGuiInputTest, AQuickCtrlSIsCtrlSThoughCtrlWentUpFirst) {
  push(ps::platform::glfwKeyEvent(GLFW_KEY_LEFT_CONTROL, true, 0));
  sAndCtrlLetGo();
  frame(expectCtrlS);
  frame([] {
    EXPECT_FALSE(ImGui::GetIO().KeyCtrl);
    EXPECT_FALSE(down(GLFW_KEY_S));
  });
}

// Ctrl held since an earlier frame, then S and Ctrl's release within one:
// without the queue's modifier rule ImGui would see a plain S.
TEST_F(ImGuiInputTest, ACtrlHeldEarlierAndLetGoWithTheKeyStillMakesTheChord) {
  push(ps::platform::glfwKeyEvent(GLFW_KEY_LEFT_CONTROL, true, 0));
  frame([] { EXPECT_TRUE(ImGui::GetIO().KeyCtrl); });
  sAndCtrlLetGo();
  frame(expectCtrlS);
  frame([] { EXPECT_FALSE(ImGui::GetIO().KeyCtrl); });
}

TEST_F(ImGuiInputTest, AClickLandsWhereThePointerWasWhenItClicked) {
  push(ps::platform::glfwPointerEvent(10, 20));
  push(ps::platform::glfwButtonEvent(0, true, 0));
  push(ps::platform::glfwPointerEvent(300, 200));
  push(ps::platform::glfwButtonEvent(0, false, 0));
  frame([] { EXPECT_FALSE(ImGui::IsMouseDown(0)); });
  frame([] {
    EXPECT_TRUE(ImGui::IsMouseClicked(0));
    EXPECT_FLOAT_EQ(ImGui::GetIO().MouseClickedPos[0].x, 10.0f);
    EXPECT_FLOAT_EQ(ImGui::GetIO().MouseClickedPos[0].y, 20.0f);
  });
  // Held and moved for a frame before the release: a drag, where ImGui's
  // drag and drop can begin.
  frame([] {
    EXPECT_TRUE(ImGui::IsMouseDown(0));
    EXPECT_FLOAT_EQ(ImGui::GetIO().MousePos.x, 300.0f);
  });
  frame([] { EXPECT_TRUE(ImGui::IsMouseReleased(0)); });
}

#if IMGUI_VERSION_NUM < 18700
// Why the queue exists: 1.86 reads state once a frame, so the same tap given
// in one frame is never seen as a press.
TEST_F(ImGuiInputTest, WithoutTheQueueATapInOneFrameIsLost) {
  push(ps::platform::glfwKeyEvent(GLFW_KEY_A, true, 0));
  push(ps::platform::glfwKeyEvent(GLFW_KEY_A, false, 0));
  frame([] { EXPECT_FALSE(pressed(GLFW_KEY_A)); }, true);
}
#endif

// The keys the UI asks for by name (ui/imgui_compat.h) are the ones the
// bridge sets: ImGui's named keys through io.KeyMap, the rest by GLFW's
// number, which compat writes without GLFW's header.
TEST_F(ImGuiInputTest, TheUisKeysAreTheBridgesKeys) {
  using ps::ui::compat::Key;
  const std::pair<Key, int> keys[] = {
      {Key::Left, GLFW_KEY_LEFT},     {Key::Right, GLFW_KEY_RIGHT},   {Key::Up, GLFW_KEY_UP},
      {Key::Down, GLFW_KEY_DOWN},     {Key::PageUp, GLFW_KEY_PAGE_UP}, {Key::PageDown, GLFW_KEY_PAGE_DOWN},
      {Key::Home, GLFW_KEY_HOME},     {Key::End, GLFW_KEY_END},       {Key::Backspace, GLFW_KEY_BACKSPACE},
      {Key::Delete, GLFW_KEY_DELETE}, {Key::Enter, GLFW_KEY_ENTER},   {Key::KeypadEnter, GLFW_KEY_KP_ENTER},
      {Key::Tab, GLFW_KEY_TAB},       {Key::Escape, GLFW_KEY_ESCAPE}, {Key::A, GLFW_KEY_A},
      {Key::C, GLFW_KEY_C},           {Key::F, GLFW_KEY_F},           {Key::G, GLFW_KEY_G},
      {Key::O, GLFW_KEY_O},           {Key::S, GLFW_KEY_S},           {Key::V, GLFW_KEY_V},
      {Key::X, GLFW_KEY_X},           {Key::Y, GLFW_KEY_Y},           {Key::Z, GLFW_KEY_Z},
      {Key::F3, GLFW_KEY_F3},         {Key::F11, GLFW_KEY_F11}};
  for (const auto& [key, glfwKey] : keys) EXPECT_EQ(ps::ui::compat::keyIndex(key), keyOf(glfwKey)) << glfwKey;
  // And Ctrl+S through the queue is compat's Ctrl+S.
  push(ps::platform::glfwKeyEvent(GLFW_KEY_LEFT_CONTROL, true, GLFW_MOD_CONTROL));
  push(ps::platform::glfwKeyEvent(GLFW_KEY_S, true, GLFW_MOD_CONTROL));
  frame([] {
    EXPECT_TRUE(ps::ui::compat::ctrlPressed(Key::S));
    EXPECT_FALSE(ps::ui::compat::ctrlPressed(Key::O));
  });
}

}  // namespace
