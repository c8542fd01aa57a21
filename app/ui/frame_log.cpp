#include "ui/frame_log.h"

#include <chrono>

namespace ps::ui {

Result<FrameLog> FrameLog::open(const std::filesystem::path& file, bool append) {
  FrameLog log;
  log.out_.open(file, std::ios::out | (append ? std::ios::app : std::ios::trunc));
  if (!log.out_) return fail("cannot write the frame log " + file.string());
  log.out_ << "# frame ui_ms scene_drawn scene_frames divisor last_full_scene_ms textures_loading scene_width scene_height swap_clock_ms" << std::endl;
  return log;
}

namespace {

// CLOCK_MONOTONIC (steady_clock's on Linux), the clock a measuring script's
// time.monotonic() reads, so it can set a frame against its own launch.
long long clockMs() {
  return std::chrono::duration_cast<std::chrono::milliseconds>(std::chrono::steady_clock::now().time_since_epoch())
      .count();
}

}  // namespace

void FrameLog::write(const FrameRecord& r) {
  out_ << frames_++ << ' ' << r.uiMs << ' ' << (r.sceneDrawn ? 1 : 0) << ' ' << r.sceneFrames << ' ' << r.divisor
       << ' ' << r.lastFullSceneMs.value_or(-1.0) << ' ' << (r.texturesLoading ? 1 : 0) << ' '
       << r.sceneWidth << ' ' << r.sceneHeight << ' ' << clockMs() << std::endl;
}

}  // namespace ps::ui
