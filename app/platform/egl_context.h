#pragma once
// A headless OpenGL context through EGL: no window, no display server. The
// scene renders into framebuffer objects, so no EGL surface is needed at all.
#include <memory>
#include <string>

#include "base/result.h"
#include "gl/loader.h"
#include "gl/thread_context.h"

namespace ps::platform {

class EglContext {
 public:
  // Tries each EGL device (EGL_EXT_platform_device: a GPU, or Mesa's software
  // device), then Mesa's surfaceless platform. Asks for OpenGL 3.3 core or
  // newer and makes the context current on this thread.
  static Result<EglContext> create();

  EglContext(EglContext&&) noexcept;
  EglContext& operator=(EglContext&&) noexcept;
  ~EglContext();

  const gl::ContextInfo& info() const { return info_; }
  // Which route gave the context: "EGL device 0", "Mesa surfaceless".
  const std::string& platform() const { return platform_; }

  // A context in this one's share group, of the same version and profile,
  // for a thread of its own (shader/build_worker.h); destroy it before this.
  Result<std::unique_ptr<gl::ThreadContext>> createShared() const;

 private:
  struct State;
  EglContext() = default;
  std::unique_ptr<State> state_;
  gl::ContextInfo info_;
  std::string platform_;
};

}  // namespace ps::platform
