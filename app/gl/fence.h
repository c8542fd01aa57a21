#pragma once
// A GL sync object: inserted after some commands, it signals once the GPU
// has finished them. Move-only; an empty Fence is "nothing to wait for".
#include <chrono>
#include <utility>

#include "gl/gl.h"

namespace ps::gl {

class Fence {
 public:
  Fence() = default;
  ~Fence() { reset(); }
  Fence(const Fence&) = delete;
  Fence& operator=(const Fence&) = delete;
  Fence(Fence&& other) noexcept : sync_(std::exchange(other.sync_, nullptr)) {}
  Fence& operator=(Fence&& other) noexcept {
    if (this != &other) {
      reset();
      sync_ = std::exchange(other.sync_, nullptr);
    }
    return *this;
  }

  // Inserts a fence after the commands issued so far (replacing any old one).
  static Fence insert();
  // True once the commands before it are done; an empty fence is done.
  // Flushes, so that a fence polled in a loop is sure to be reached.
  bool signaled() const;
  // Blocks until it is signaled or the timeout passes; true when signaled.
  bool wait(std::chrono::nanoseconds timeout) const;
  void reset();
  explicit operator bool() const { return sync_ != nullptr; }

 private:
  explicit Fence(GLsync sync) : sync_(sync) {}
  GLsync sync_ = nullptr;
};

}  // namespace ps::gl
