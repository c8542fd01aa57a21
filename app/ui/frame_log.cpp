#include "ui/frame_log.h"

namespace ps::ui {

Result<FrameLog> FrameLog::open(const std::filesystem::path& file, bool append) {
  FrameLog log;
  log.out_.open(file, std::ios::out | (append ? std::ios::app : std::ios::trunc));
  if (!log.out_) return fail("cannot write the frame log " + file.string());
  log.out_ << "# frame ui_ms scene_drawn scene_frames divisor last_full_scene_ms textures_loading scene_width scene_height" << std::endl;
  return log;
}

void FrameLog::write(const FrameRecord& r) {
  out_ << frames_++ << ' ' << r.uiMs << ' ' << (r.sceneDrawn ? 1 : 0) << ' ' << r.sceneFrames << ' ' << r.divisor
       << ' ' << r.lastFullSceneMs.value_or(-1.0) << ' ' << (r.texturesLoading ? 1 : 0) << ' '
       << r.sceneWidth << ' ' << r.sceneHeight << std::endl;
}

}  // namespace ps::ui
