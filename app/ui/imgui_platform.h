#pragma once
// How ImGui learns about the window it draws into: its size, the time
// between frames, input and the cursor. That is ImGui's "platform backend";
// the renderer backend (OpenGL 3) is the same everywhere. A window on screen
// has GLFW's backend (window/glfw_imgui_platform.h, outside this layer, so
// that ui links no window system); the offscreen window has the one here,
// which tells ImGui the framebuffer's size and the time, and no input.
#include <chrono>

#include "platform/window.h"

namespace ps::ui {

class ImGuiPlatform {
 public:
  ImGuiPlatform() = default;
  ImGuiPlatform(const ImGuiPlatform&) = delete;
  ImGuiPlatform& operator=(const ImGuiPlatform&) = delete;
  virtual ~ImGuiPlatform() = default;

  // The screen's content scale (HiDPI), asked once before init().
  virtual float contentScale() const = 0;
  // After ImGui's context exists, before the renderer backend starts.
  virtual void init() = 0;
  // Before each ImGui::NewFrame.
  virtual void newFrame() = 0;
  // Before ImGui's context goes.
  virtual void shutdown() = 0;
  // Whether input waits for the coming frames (a window's queue hands each
  // frame at most one change of a key, platform/input_queue.h).
  virtual bool inputQueued() const { return false; }
};

class OffscreenImGuiPlatform final : public ImGuiPlatform {
 public:
  explicit OffscreenImGuiPlatform(const platform::Window& window) : window_(window) {}
  float contentScale() const override { return window_.contentScale(); }
  void init() override;
  void newFrame() override;
  void shutdown() override;

 private:
  const platform::Window& window_;
  std::chrono::steady_clock::time_point last_{};
};

}  // namespace ps::ui
