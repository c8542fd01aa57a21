#pragma once
// One line per UI frame, for measuring the window from outside (the
// --frame-log option; tools/bench-typing reads it, as does a GUI test):
//   <frame> <ui_ms> <scene_drawn 0|1> <scene_frames> <divisor> <last_full_scene_ms> <textures_loading 0|1>
//   <scene_width> <scene_height> <swap_clock_ms>
// ui_ms is the frame's wall time, from the start of its work to the end of
// its buffer swap; scene_frames counts scene draws so far, previews included;
// divisor is 1 for a full-size image on screen, else the preview's; the last
// full-scene column is -1 until a full frame has been timed; textures_loading
// is 1 while an image the program samples is still being read, so its
// placeholder is what the frame shows (live/texture_loader.h); the scene's
// size is the latest scene draw's, in pixels (0 0 before the first);
// swap_clock_ms is CLOCK_MONOTONIC in milliseconds when the line is written,
// just after the swap (tools/bench-first-frame sets it against the launch).
// Each line is flushed, so a reader sees it while the window runs.
#include <cstdint>
#include <filesystem>
#include <fstream>
#include <optional>

#include "base/result.h"

namespace ps::ui {

struct FrameRecord {
  double uiMs = 0.0;
  bool sceneDrawn = false;
  std::uint64_t sceneFrames = 0;
  int divisor = 1;
  std::optional<double> lastFullSceneMs;
  bool texturesLoading = false;
  int sceneWidth = 0, sceneHeight = 0;
};

class FrameLog {
 public:
  // append: after the lines already there (the same window's next scene),
  // which a header line (a comment) separates.
  static Result<FrameLog> open(const std::filesystem::path& file, bool append = false);
  void write(const FrameRecord& record);

 private:
  std::ofstream out_;
  std::uint64_t frames_ = 0;
};

}  // namespace ps::ui
