#pragma once
// A window with no screen: a framebuffer object of a fixed size on an EGL
// context, so that the whole IDE draws headless (bench frames' IDE figure,
// and the GL test that draws its panels). No events arrive; requestClose
// and postEmptyEvent work as a window's do, so a loop driven by run() ends
// and wakes as it would on screen.
#include <memory>

#include "base/result.h"
#include "gl/framebuffer.h"
#include "platform/egl_context.h"
#include "platform/window.h"

namespace ps::platform {

class OffscreenWindow final : public Window {
 public:
  // An RGBA8 framebuffer of width x height on the context, which must be
  // current on this thread and outlive the window.
  static Result<OffscreenWindow> create(EglContext& context, int width, int height);

  OffscreenWindow(OffscreenWindow&&) noexcept;
  OffscreenWindow& operator=(OffscreenWindow&&) noexcept;
  ~OffscreenWindow() override;

  // No event ever arrives, so there is nobody to hand one to.
  void setInputHandler(InputHandler* /*handler*/) override {}
  void pollEvents() override {}
  void waitEvents(double timeoutSeconds) override;
  void postEmptyEvent() override;
  // Submits the frame's work, as a swap does; nothing is shown.
  void swapBuffers() override;
  bool shouldClose() const override { return closeRequested_; }
  void requestClose() override { closeRequested_ = true; }
  void cancelClose() override { closeRequested_ = false; }
  void hide() override {}  // nothing is on screen
  void framebufferSize(int& width, int& height) const override;
  unsigned framebuffer() const override { return framebuffer_.id(); }
  float contentScale() const override { return 1.0f; }
  const gl::ContextInfo& info() const override { return context_->info(); }
  Result<std::unique_ptr<gl::ThreadContext>> createSharedContext() const override {
    return context_->createShared();
  }

 private:
  OffscreenWindow() = default;
  struct Wake;  // what postEmptyEvent signals, shared with other threads
  EglContext* context_ = nullptr;
  gl::Renderbuffer colour_;
  gl::Framebuffer framebuffer_;
  int width_ = 0, height_ = 0;
  bool closeRequested_ = false;
  std::unique_ptr<Wake> wake_;
};

}  // namespace ps::platform
