#pragma once
// A GLFW window with an OpenGL 3.3 core context, made current on creation.
// GLFW itself is initialised and terminated by this object, so there is no
// global set-up elsewhere; only one window exists at a time.
#include <memory>
#include <string>

#include "base/result.h"
#include "platform/input_event.h"
#include "platform/window.h"

struct GLFWwindow;

namespace ps::platform {

struct WindowConfig {
  std::string title = "ProgrammableShading";
  int width = 1024;
  int height = 768;
};

class GlfwWindow final : public Window {
 public:
  // Public so that the window's GLFW callbacks (in the .cpp) may name it.
  struct State;

  // On a machine that cannot give 3.3 core, the error names what it offers.
  static Result<GlfwWindow> create(const WindowConfig& config);

  GlfwWindow(GlfwWindow&&) noexcept;
  GlfwWindow& operator=(GlfwWindow&&) noexcept;
  ~GlfwWindow() override;

  void setInputHandler(InputHandler* handler) override;
  // Every key (in GLFW's numbering), character, button, pointer, wheel and
  // focus event as it comes, for the UI's input queue; null: none.
  void setInputEventSink(InputEventSink* sink);
  void pollEvents() override;
  void waitEvents(double timeoutSeconds) override;
  void postEmptyEvent() override;
  void swapBuffers() override;
  bool shouldClose() const override;
  void requestClose() override;
  void cancelClose() override;
  void hide() override;
  void framebufferSize(int& width, int& height) const override;
  unsigned framebuffer() const override { return 0; }
  float contentScale() const override;
  const gl::ContextInfo& info() const override { return info_; }
  GLFWwindow* native() const;
  // It lives in a hidden window, as X11 has no context without one.
  Result<std::unique_ptr<gl::ThreadContext>> createSharedContext() const override;

 private:
  GlfwWindow() = default;
  std::unique_ptr<State> state_;
  gl::ContextInfo info_;
};

}  // namespace ps::platform
