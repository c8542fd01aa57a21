#include "bench/frame_timer.h"

#include <algorithm>
#include <cctype>
#include <chrono>
#include <ctime>

namespace ps::bench {

FrameClock clockFor(const gl::ContextInfo& info) {
  std::string renderer = info.renderer;
  std::transform(renderer.begin(), renderer.end(), renderer.begin(), [](unsigned char c) { return std::tolower(c); });
  for (const char* software : {"llvmpipe", "softpipe", "swiftshader", "software", "swrast"})
    if (renderer.find(software) != std::string::npos) return FrameClock::WallFinish;
  return FrameClock::GpuTimer;
}

const char* clockName(FrameClock clock) {
  return clock == FrameClock::GpuTimer ? "GL_TIME_ELAPSED" : "wall clock to glFinish";
}

namespace {

double processCpuMs() {
  timespec t{};
  clock_gettime(CLOCK_PROCESS_CPUTIME_ID, &t);
  return double(t.tv_sec) * 1e3 + double(t.tv_nsec) / 1e6;
}

}  // namespace

FrameTimer::FrameTimer(FrameClock clock) : clock_(clock) {
  if (clock_ == FrameClock::GpuTimer) glGenQueries(1, &query_);
}

FrameTimer::~FrameTimer() {
  if (query_ != 0) glDeleteQueries(1, &query_);
}

FrameTime FrameTimer::time(const std::function<void()>& frame) const {
  using Clock = std::chrono::steady_clock;
  glFinish();
  FrameTime t;
  const double cpuStart = processCpuMs();
  const auto start = Clock::now();
  if (query_ != 0) glBeginQuery(GL_TIME_ELAPSED, query_);
  frame();
  t.submitMs = std::chrono::duration<double, std::milli>(Clock::now() - start).count();
  if (query_ != 0) glEndQuery(GL_TIME_ELAPSED);
  glFinish();
  t.wallMs = std::chrono::duration<double, std::milli>(Clock::now() - start).count();
  t.cpuMs = processCpuMs() - cpuStart;
  t.ms = t.wallMs;
  if (query_ != 0) {
    GLuint64 ns = 0;
    glGetQueryObjectui64v(query_, GL_QUERY_RESULT, &ns);
    t.ms = double(ns) / 1.0e6;
  }
  return t;
}

}  // namespace ps::bench
