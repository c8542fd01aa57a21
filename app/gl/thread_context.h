#pragma once
// A second GL context, in the share group of the one that made it, for a
// thread of its own. Programs, shaders, buffers and textures are shared
// within a share group; vertex arrays and framebuffers are not, so whoever
// draws on it makes its own.
//
// The window system makes it (platform::GlfwWindow, platform::EglContext);
// gl names no window system, so this interface is all the worker that uses
// it (shader/build_worker.h) sees. A context is current on one thread at a
// time: the worker's thread takes it with makeCurrent() and gives it up with
// release() before it ends, and the owner destroys it on the thread that
// made it (GLFW requires that).
namespace ps::gl {

class ThreadContext {
 public:
  ThreadContext() = default;
  ThreadContext(const ThreadContext&) = delete;
  ThreadContext& operator=(const ThreadContext&) = delete;
  virtual ~ThreadContext() = default;

  // On the calling thread; false when the window system refuses.
  virtual bool makeCurrent() = 0;
  virtual void release() = 0;
};

}  // namespace ps::gl
