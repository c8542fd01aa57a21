#pragma once
// How `bench frames` times one frame. On a software renderer (llvmpipe) the
// frame is the CPU's work, and a timer query measures only its submission,
// so the clock is the wall, from before the first call to after glFinish.
// On a GPU the clock is GL_TIME_ELAPSED, the GPU's own time between the
// frame's first and last command; the wall time (to glFinish) is kept too,
// as the figure that includes the CPU's part, and so is the process's CPU
// time over the frame: on llvmpipe, whose threads do the drawing, it is the
// frame's work, which other programs on the machine inflate far less than
// its wall time.
#include <functional>
#include <string>

#include "gl/gl.h"
#include "gl/loader.h"

namespace ps::bench {

enum class FrameClock { WallFinish, GpuTimer };

// WallFinish for llvmpipe, softpipe, SwiftShader and any renderer that calls
// itself software; GpuTimer otherwise.
FrameClock clockFor(const gl::ContextInfo& info);
const char* clockName(FrameClock clock);

struct FrameTime {
  double ms = 0.0;      // by the run's clock
  double wallMs = 0.0;  // the wall, to glFinish
  double cpuMs = 0.0;   // the process's CPU time (every thread) over the same span
  // The wall until the frame's last call returned, before glFinish: the
  // CPU's part where the driver queues the work (a GPU's), all of it where
  // the driver draws as it is called.
  double submitMs = 0.0;
};

class FrameTimer {
 public:
  explicit FrameTimer(FrameClock clock);
  ~FrameTimer();
  FrameTimer(const FrameTimer&) = delete;
  FrameTimer& operator=(const FrameTimer&) = delete;

  // Finishes what is queued, then draws the frame and times it.
  FrameTime time(const std::function<void()>& frame) const;
  FrameClock clock() const { return clock_; }

 private:
  FrameClock clock_;
  GLuint query_ = 0;
};

}  // namespace ps::bench
