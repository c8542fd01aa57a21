#pragma once
#include <cstdint>
#include <optional>
#include <string>

#include "live/shader_session.h"
#include "ui/frame_stats.h"

namespace ps::ui {

// The scene image as the status line tells of it (ui/scene_view.h).
struct SceneStatus {
  std::uint64_t framesDrawn = 0;
  int divisor = 1;                    // > 1: a preview is on screen
  std::optional<double> lastFullMs;   // the last full frame's measured cost
  bool fastViewport = false;          // View > Viewport quality is fast
  bool building = false;              // an edit is on the build thread
};

// One line along the bottom: fps, frame time, how many scene frames were
// drawn and what the last full one cost (the UI redraws without them), a
// fast viewport's format, a preview's resolution while one shows, and the last reload with its
// latency from the file event to the first frame that showed it, or that an
// edit is being built.
void drawStatusBar(const FrameStats& stats, const SceneStatus& scene, const live::ShaderSession& shaders);

// "preview at 1/2 resolution while dragging", or empty for a full image.
std::string previewNote(int divisor);

}  // namespace ps::ui
