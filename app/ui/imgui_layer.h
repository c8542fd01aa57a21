#pragma once
// Dear ImGui's context and its GLFW and OpenGL 3 backends, owned together:
// created after the window's context is current, destroyed before it goes.
// The context also owns the window layout, kept in the user's imgui.ini
// (ui/layout_file.h).
#include <string>

struct GLFWwindow;

namespace ps::ui {

class ImGuiLayer {
 public:
  explicit ImGuiLayer(GLFWwindow* window);
  ~ImGuiLayer();
  ImGuiLayer(const ImGuiLayer&) = delete;
  ImGuiLayer& operator=(const ImGuiLayer&) = delete;

  void beginFrame();
  // Builds the draw lists and draws them into the bound window framebuffer.
  void endFrame();
  // Input ImGui has queued but not yet applied: its queue hands a frame at
  // most one press or release of a key or button (so that a tap shorter than
  // a frame still registers), and the rest wait for the following frames.
  bool inputQueued() const;

 private:
  std::string iniFile_;  // io.IniFilename points into it; empty: not kept
};

}  // namespace ps::ui
