#pragma once
// What the IDE needs of the thing it draws into: a framebuffer of a size,
// events, a swap, and a context to share with its build thread. The GLFW
// window (platform/glfw_window.h) is the one users see; the offscreen
// window (platform/offscreen_window.h) is the same IDE headless on EGL, so
// that bench frames measures the whole IDE on a machine with no display.
// The UI layer sees only this, so it links no window system.
#include <memory>

#include "base/result.h"
#include "gl/loader.h"
#include "gl/thread_context.h"
#include "platform/input.h"

namespace ps::platform {

class Window {
 public:
  virtual ~Window() = default;

  // Events go to the handler from inside pollEvents/waitEvents.
  virtual void setInputHandler(InputHandler* handler) = 0;
  virtual void pollEvents() = 0;
  // Sleeps until an event arrives, or at most timeoutSeconds; 0 waits as
  // long as it takes.
  virtual void waitEvents(double timeoutSeconds) = 0;
  // Wakes waitEvents from another thread.
  virtual void postEmptyEvent() = 0;
  virtual void swapBuffers() = 0;
  virtual bool shouldClose() const = 0;
  virtual void requestClose() = 0;
  // Undoes a close request, e.g. to ask about unsaved edits first.
  virtual void cancelClose() = 0;
  // Takes the window off the screen at once, for a quit that must still
  // wait (a shader build in the driver cannot be stopped midway).
  virtual void hide() = 0;

  // The framebuffer is what GL draws into; on HiDPI screens it is larger
  // than the window, whose size is in screen coordinates.
  virtual void framebufferSize(int& width, int& height) const = 0;
  // The GL name of that framebuffer: 0 (the window system's) for a window
  // on screen, a framebuffer object offscreen.
  virtual unsigned framebuffer() const = 0;
  // How much the desktop magnifies this window's screen (1 on a plain
  // screen, 2 on a HiDPI one); onContentScale tells when it changes.
  virtual float contentScale() const = 0;
  virtual const gl::ContextInfo& info() const = 0;

  // A context in this window's share group, of the same version and
  // profile, for a thread of its own (shader/build_worker.h). Call it on
  // this window's thread and destroy it there, before the window.
  virtual Result<std::unique_ptr<gl::ThreadContext>> createSharedContext() const = 0;

 protected:
  // Moved only as the object it is (Result<GlfwWindow>), never through this.
  Window() = default;
  Window(Window&&) = default;
  Window& operator=(Window&&) = default;
};

}  // namespace ps::platform
