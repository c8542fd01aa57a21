#include "render/async_readback.h"

#include <algorithm>
#include <cassert>
#include <cstdint>
#include <string>

namespace ps::render {

namespace {

constexpr std::size_t kBytesPerPixel = 4 * sizeof(float);

}  // namespace

Result<AsyncReadback> AsyncReadback::create(int width, int height, int depth) {
  if (width <= 0 || height <= 0) {
    return fail("readback size must be positive, got " + std::to_string(width) + "x" + std::to_string(height));
  }
  if (depth < 1) return fail("a readback ring needs at least one buffer, asked for " + std::to_string(depth));
  // GL sizes buffers in signed pointer-sized integers.
  if (std::int64_t(width) * height > PTRDIFF_MAX / std::int64_t(kBytesPerPixel)) {
    return fail("readback size " + std::to_string(width) + "x" + std::to_string(height) + " is too large");
  }

  AsyncReadback r;
  r.width_ = width;
  r.height_ = height;
  r.readFbo_ = gl::Framebuffer::create();
  r.slots_.resize(std::size_t(depth));
  const std::size_t bytes = r.bytes();
  for (Slot& slot : r.slots_) {
    slot.buffer = gl::Buffer::create();
    slot.buffer.upload(GL_PIXEL_PACK_BUFFER, nullptr, bytes, GL_STREAM_READ);
    // A refused store leaves the buffer empty (GL_OUT_OF_MEMORY); asking for
    // the size it got catches that without disturbing the error flag.
    GLint64 got = 0;
    glGetBufferParameteri64v(GL_PIXEL_PACK_BUFFER, GL_BUFFER_SIZE, &got);
    if (std::uint64_t(got) != bytes) {
      glBindBuffer(GL_PIXEL_PACK_BUFFER, 0);
      return fail("the driver refused a " + std::to_string(bytes >> 20) + " MiB readback buffer for " +
                  std::to_string(width) + "x" + std::to_string(height) + " frames (out of memory?)");
    }
  }
  glBindBuffer(GL_PIXEL_PACK_BUFFER, 0);
  return r;
}

std::size_t AsyncReadback::bytes() const { return std::size_t(width_) * std::size_t(height_) * kBytesPerPixel; }

void AsyncReadback::start(const RenderTarget& target, std::int64_t tag) {
  assert(!full() && "collect() a frame before starting another");
  assert(target.width() == width_ && target.height() == height_);
  Slot& slot = slots_[std::size_t(next_)];

  // Attached afresh each time: a texture deleted while attached to an
  // unbound framebuffer lives on there, so a remembered name could read a
  // dead target. Detached afterwards so this ring does not keep it alive.
  readFbo_.bind(GL_READ_FRAMEBUFFER);
  glFramebufferTexture2D(GL_READ_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, GL_TEXTURE_2D, target.colorTexture().id(), 0);
  glReadBuffer(GL_COLOR_ATTACHMENT0);
  glBindBuffer(GL_PIXEL_PACK_BUFFER, slot.buffer.id());
  glPixelStorei(GL_PACK_ALIGNMENT, 1);
  // With a pack buffer bound the pointer is an offset into it; the call
  // returns once the copy is queued.
  glReadPixels(0, 0, width_, height_, GL_RGBA, GL_FLOAT, nullptr);
  slot.fence = gl::Fence::insert();
  slot.tag = tag;
  glFramebufferTexture2D(GL_READ_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, GL_TEXTURE_2D, 0, 0);
  glBindBuffer(GL_PIXEL_PACK_BUFFER, 0);
  glBindFramebuffer(GL_READ_FRAMEBUFFER, 0);

  next_ = (next_ + 1) % depth();
  ++pending_;
}

std::optional<ReadbackFrame> AsyncReadback::collect(bool wait) {
  if (pending_ == 0) return std::nullopt;
  Slot& slot = slots_[std::size_t((next_ - pending_ + depth()) % depth())];
  // Waiting needs no fence: mapping the buffer itself waits for the copy.
  if (!wait && !slot.fence.signaled()) return std::nullopt;

  ReadbackFrame frame;
  frame.tag = slot.tag;
  slot.fence.reset();
  --pending_;

  glBindBuffer(GL_PIXEL_PACK_BUFFER, slot.buffer.id());
  const auto* bottomUp =
      static_cast<const float*>(glMapBufferRange(GL_PIXEL_PACK_BUFFER, 0, GLsizeiptr(bytes()), GL_MAP_READ_BIT));
  if (bottomUp) {
    frame.image = Image(width_, height_, 4);
    copyRowsFlipped(bottomUp, frame.image.pixels.data(), width_, height_, 4);
    glUnmapBuffer(GL_PIXEL_PACK_BUFFER);
  }
  glBindBuffer(GL_PIXEL_PACK_BUFFER, 0);
  return frame;
}

}  // namespace ps::render
