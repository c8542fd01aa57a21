#pragma once
// A GLFW window with an OpenGL 3.3 core context, made current on creation.
// GLFW itself is initialised and terminated by this object, so there is no
// global set-up elsewhere; only one window exists at a time.
#include <memory>
#include <string>

#include "base/result.h"
#include "gl/loader.h"
#include "gl/thread_context.h"
#include "platform/input.h"

struct GLFWwindow;

namespace ps::platform {

struct WindowConfig {
  std::string title = "ProgrammableShading";
  int width = 1024;
  int height = 768;
};

class GlfwWindow {
 public:
  // On a machine that cannot give 3.3 core, the error names what it offers.
  static Result<GlfwWindow> create(const WindowConfig& config);

  GlfwWindow(GlfwWindow&&) noexcept;
  GlfwWindow& operator=(GlfwWindow&&) noexcept;
  ~GlfwWindow();

  // Events go to the handler from inside pollEvents/waitEvents.
  void setInputHandler(InputHandler* handler);
  void pollEvents();
  // Sleeps until an event arrives, or at most timeoutSeconds; 0 waits as
  // long as it takes.
  void waitEvents(double timeoutSeconds);
  // Wakes waitEvents from another thread.
  void postEmptyEvent();
  void swapBuffers();
  bool shouldClose() const;
  void requestClose();
  // Undoes a close request, e.g. to ask about unsaved edits first.
  void cancelClose();

  // The framebuffer is what GL draws into; on HiDPI screens it is larger than
  // the window, whose size is in screen coordinates.
  void framebufferSize(int& width, int& height) const;
  // How much the desktop magnifies this window's screen (1 on a plain
  // screen, 2 on a HiDPI one); onContentScale tells when it changes.
  float contentScale() const;
  const gl::ContextInfo& info() const { return info_; }
  GLFWwindow* native() const;

  // A context in this window's share group, of the same version and
  // profile, for a thread of its own (shader/build_worker.h). It lives in a
  // hidden window, as X11 has no context without one. Call it on this
  // window's thread and destroy it there, before the window.
  Result<std::unique_ptr<gl::ThreadContext>> createSharedContext() const;

 private:
  struct State;
  GlfwWindow() = default;
  std::unique_ptr<State> state_;
  gl::ContextInfo info_;
};

}  // namespace ps::platform
