#include "gl/fence.h"

#include <cstdint>

namespace ps::gl {

Fence Fence::insert() { return Fence(glFenceSync(GL_SYNC_GPU_COMMANDS_COMPLETE, 0)); }

bool Fence::signaled() const {
  if (!sync_) return true;
  // A zero timeout only polls; the flush bit makes sure the fence has been
  // submitted, or a loop of polls could wait on a command still in a buffer.
  const GLenum r = glClientWaitSync(sync_, GL_SYNC_FLUSH_COMMANDS_BIT, 0);
  return r == GL_ALREADY_SIGNALED || r == GL_CONDITION_SATISFIED;
}

bool Fence::wait(std::chrono::nanoseconds timeout) const {
  if (!sync_) return true;
  const std::int64_t ns = timeout.count();
  // GL takes an unsigned count: a negative timeout means "do not wait".
  const GLuint64 glTimeout = ns <= 0 ? 0 : GLuint64(ns);
  const GLenum r = glClientWaitSync(sync_, GL_SYNC_FLUSH_COMMANDS_BIT, glTimeout);
  return r == GL_ALREADY_SIGNALED || r == GL_CONDITION_SATISFIED;
}

void Fence::reset() {
  if (sync_) glDeleteSync(sync_);
  sync_ = nullptr;
}

}  // namespace ps::gl
