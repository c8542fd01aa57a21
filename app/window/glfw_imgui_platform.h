#pragma once
// Our GLFW bridge to ImGui, the IDE's platform backend (ui/imgui_platform.h)
// for a window on screen: the display size and scale, the time, the cursor
// shape, the clipboard, and input through our own queue
// (platform/input_queue.h), so that no tap or chord is lost at a software
// renderer's few frames a second. Kept out of ui so that the panels link no
// window system.
#include <array>

#include "platform/glfw_window.h"
#include "platform/input_queue.h"
#include "ui/imgui_platform.h"

struct GLFWcursor;

namespace ps::window {

class GlfwImGuiPlatform final : public ui::ImGuiPlatform, private platform::InputEventSink {
 public:
  explicit GlfwImGuiPlatform(platform::GlfwWindow& window) : window_(window) {}
  ~GlfwImGuiPlatform() override;
  float contentScale() const override { return window_.contentScale(); }
  void init() override;
  void newFrame() override;
  void shutdown() override;
  bool inputQueued() const override { return !queue_.empty(); }

 private:
  void onInputEvent(const platform::InputEvent& event) override;
  void updateCursor();

  platform::GlfwWindow& window_;
  platform::InputQueue queue_;
  double lastTime_ = 0.0;
  // GLFW's standard shapes, indexed by ImGuiMouseCursor; null where GLFW
  // has none (the arrow stands in).
  std::array<GLFWcursor*, 16> cursors_{};
  int shownCursor_ = -2;  // ImGuiMouseCursor last set; -2: none yet
  bool started_ = false;
};

}  // namespace ps::window
