#include "platform/offscreen_window.h"

#include <chrono>
#include <condition_variable>
#include <mutex>
#include <string>

#include "gl/gl.h"

namespace ps::platform {

struct OffscreenWindow::Wake {
  std::mutex mutex;
  std::condition_variable cv;
  bool posted = false;
};

Result<OffscreenWindow> OffscreenWindow::create(EglContext& context, int width, int height) {
  if (width <= 0 || height <= 0)
    return fail("an offscreen window needs a size, not " + std::to_string(width) + "x" + std::to_string(height));
  OffscreenWindow w;
  w.context_ = &context;
  w.width_ = width;
  w.height_ = height;
  w.colour_ = gl::Renderbuffer::create(GL_RGBA8, width, height, 0);
  w.framebuffer_ = gl::Framebuffer::create();
  w.framebuffer_.attach(GL_COLOR_ATTACHMENT0, w.colour_);
  const GLenum status = w.framebuffer_.status();
  glBindFramebuffer(GL_FRAMEBUFFER, 0);
  if (status != GL_FRAMEBUFFER_COMPLETE)
    return fail(std::string("the offscreen window's framebuffer is ") + gl::framebufferStatusName(status));
  w.wake_ = std::make_unique<Wake>();
  return w;
}

OffscreenWindow::OffscreenWindow(OffscreenWindow&&) noexcept = default;
OffscreenWindow& OffscreenWindow::operator=(OffscreenWindow&&) noexcept = default;
OffscreenWindow::~OffscreenWindow() = default;

void OffscreenWindow::waitEvents(double timeoutSeconds) {
  std::unique_lock lock(wake_->mutex);
  const auto posted = [this] { return wake_->posted; };
  if (timeoutSeconds > 0.0) {
    wake_->cv.wait_for(lock, std::chrono::duration<double>(timeoutSeconds), posted);
  } else {
    wake_->cv.wait(lock, posted);
  }
  wake_->posted = false;
}

void OffscreenWindow::postEmptyEvent() {
  {
    std::lock_guard lock(wake_->mutex);
    wake_->posted = true;
  }
  wake_->cv.notify_one();
}

void OffscreenWindow::swapBuffers() { glFlush(); }

void OffscreenWindow::framebufferSize(int& width, int& height) const {
  width = width_;
  height = height_;
}

}  // namespace ps::platform
