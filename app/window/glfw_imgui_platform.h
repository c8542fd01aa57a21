#pragma once
// ImGui's GLFW backend as the IDE's platform backend (ui/imgui_platform.h):
// input, the cursor, the clipboard and the content scale of a window on
// screen. Kept out of ui so that the panels link no window system.
#include "platform/glfw_window.h"
#include "ui/imgui_platform.h"

namespace ps::window {

class GlfwImGuiPlatform final : public ui::ImGuiPlatform {
 public:
  explicit GlfwImGuiPlatform(const platform::GlfwWindow& window) : window_(window.native()) {}
  float contentScale() const override;
  void init() override;
  void newFrame() override;
  void shutdown() override;

 private:
  GLFWwindow* window_;
};

}  // namespace ps::window
