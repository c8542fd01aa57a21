#pragma once
// Reading frames back without waiting for them. start() asks the driver to
// copy a target's resolved colour into a pixel buffer object and returns at
// once; the copy runs behind the frames that follow, and collect() maps the
// buffer only when its fence says the copy is done. A ring of `depth`
// buffers keeps that many frames in flight.
//
// glReadPixels into client memory, the plain path (RenderTarget::
// readPixels), makes the CPU wait for the frame to finish drawing and for
// the copy; with these buffers it waits only when the ring is full.
#include <cstddef>
#include <cstdint>
#include <optional>
#include <vector>

#include "base/result.h"
#include "gl/buffer.h"
#include "gl/fence.h"
#include "gl/framebuffer.h"
#include "base/image.h"
#include "render/render_target.h"

namespace ps::render {

struct ReadbackFrame {
  std::int64_t tag = 0;  // what start() was given: the frame's index
  Image image;           // RGBA floats, top row first, as RenderTarget::readPixels
};

class AsyncReadback {
 public:
  // Buffers for width x height RGBA float frames; depth >= 1.
  static Result<AsyncReadback> create(int width, int height, int depth);

  int width() const { return width_; }
  int height() const { return height_; }
  int depth() const { return int(slots_.size()); }
  int pending() const { return pending_; }
  bool full() const { return pending_ == depth(); }

  // Starts copying target (same size, already resolved) into the next free
  // buffer. Asserts that one is free: collect() first when full().
  void start(const RenderTarget& target, std::int64_t tag);
  // The oldest frame in flight. With wait=false, nothing unless its copy has
  // finished; with wait=true it blocks until it has. Frames come out in the
  // order they were started. Should the driver refuse to map the buffer
  // (out of memory), the frame comes out with an empty image.
  std::optional<ReadbackFrame> collect(bool wait);

 private:
  struct Slot {
    gl::Buffer buffer;
    gl::Fence fence;
    std::int64_t tag = 0;
  };
  std::size_t bytes() const;
  int width_ = 0;
  int height_ = 0;
  // Reads the target's resolved texture: RenderTarget keeps its own
  // framebuffer private, and attaching the texture here is as fast.
  gl::Framebuffer readFbo_;
  std::vector<Slot> slots_;
  int next_ = 0;     // slot start() fills next
  int pending_ = 0;  // slots between the oldest in flight and next_
};

}  // namespace ps::render
