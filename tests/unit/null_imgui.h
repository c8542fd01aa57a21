#pragma once
// Dear ImGui with no window and no renderer, for the unit tests that draw
// panels. The font atlas is built (ImGui 1.86 refuses a frame without one;
// no renderer ever takes it), the keys are mapped as the window bridge maps
// them (window/glfw_imgui_keys.h), and input takes the IDE's own path: the
// events wait in an input queue (platform/input_queue.h) and each frame
// hands ImGui its share (ui/imgui_input.h), so a test types and clicks as
// the user would, a key's press and release in two frames.
#include <imgui.h>

#include <cfloat>
#include <string>

#include "platform/input_queue.h"
#include "ui/imgui_input.h"
#include "window/glfw_imgui_keys.h"

namespace ps::test {

class NullImGui {
 public:
  explicit NullImGui(ImVec2 display = ImVec2(800.0f, 600.0f)) : context_(ImGui::CreateContext()) {
    ImGuiIO& io = ImGui::GetIO();
    io.IniFilename = nullptr;  // no imgui.ini in the working directory
    io.LogFilename = nullptr;
    io.DisplaySize = display;
    io.DeltaTime = 1.0f / 60.0f;
    unsigned char* pixels = nullptr;
    int width = 0, height = 0;
    io.Fonts->GetTexDataAsRGBA32(&pixels, &width, &height);
    window::mapImGuiKeys(io);
    io.MousePos = ImVec2(-FLT_MAX, -FLT_MAX);
  }
  ~NullImGui() { ImGui::DestroyContext(context_); }
  NullImGui(const NullImGui&) = delete;
  NullImGui& operator=(const NullImGui&) = delete;

  // A key by GLFW's number, pressed and released; ctrl: with Ctrl held.
  void tap(int glfwKey, bool ctrl = false) {
    key(glfwKey, true, ctrl);
    key(glfwKey, false, ctrl);
  }
  void key(int glfwKey, bool down, bool ctrl = false) {
    platform::InputEvent e = event(platform::InputEvent::Type::Key, window::imguiKeyCode(glfwKey), down);
    e.mods.ctrl = ctrl;
    queue_.push(e);
  }
  // Typed text, a character event per byte (ASCII only).
  void type(const std::string& text) {
    for (const char c : text) queue_.push(event(platform::InputEvent::Type::Char, static_cast<unsigned char>(c)));
  }
  void mouseAt(float x, float y) {
    platform::InputEvent e = event(platform::InputEvent::Type::MousePos);
    e.x = x;
    e.y = y;
    queue_.push(e);
  }
  void mouseAway() { mouseAt(-FLT_MAX, -FLT_MAX); }
  void mouseButton(int button, bool down) { queue_.push(event(platform::InputEvent::Type::MouseButton, button, down)); }

  // ImGui::NewFrame with this frame's share of the input.
  void newFrame() {
    ImGui::GetIO().DeltaTime = 1.0f / 60.0f;
    ui::applyInputEvents(queue_.takeFrame());
    ImGui::NewFrame();
  }

 private:
  static platform::InputEvent event(platform::InputEvent::Type type, int code = 0, bool down = false) {
    platform::InputEvent e;
    e.type = type;
    e.code = code;
    e.down = down;
    return e;
  }

  ImGuiContext* context_ = nullptr;
  platform::InputQueue queue_;
};

}  // namespace ps::test
