#pragma once
// bench frames' IDE figure (issue 15): the whole IDE drawn offscreen (every
// panel of the default layout, the editor holding phong.frag, the Log
// holding 50 warnings) against the scene alone, as a ratio.
//
// The IDE is ui::IdeApp in a platform::OffscreenWindow on the run's EGL
// context, with the scene redrawn on every frame (RedrawPolicy::Always:
// displacement.vert + phong.frag, the plane of 256 quads a side). The scene
// alone is render::drawFrame of the same session into a target of the
// Viewport's size and format, the draw the IDE makes inside its frame. The
// two take turns (bench/frames_measure.h); the figure is the wall to
// glFinish on every renderer: the IDE's frame is CPU work (ImGui's layout)
// as much as GPU work, which a GPU timer would not see. On a GPU,
// GL_TIME_ELAPSED is kept beside it.
//
// Where the time goes: a second IDE of the same scene, redrawn only on a
// change and with time paused, so its frames draw the panels alone (the
// scene's picture kept, as after a hover or a keystroke), again in turns
// with the scene alone; and each frame's submission, the wall until its last
// call returned, before glFinish.
//
// No user setting is read or written: the layout is the default one, at
// scale 1, whatever the user's layout.json and UI scale say.
#include "base/result.h"
#include "bench/bench_frames.h"
#include "bench/frames_report.h"
#include "platform/egl_context.h"

namespace ps::ide_bench {

struct IdeFramesOptions {
  int width = 1600, height = 1000;  // the window, as bench/ide_overhead.sh sizes it
  bool quick = false;               // the renderer's default viewport only, and few frames (CI)
  double seconds = 10.0;            // per viewport quality: fewer frames (at least 5) where the most would take longer
};

// The renderer's default viewport quality first (fast on llvmpipe, full on
// a GPU), then the other. The context must be current on this thread.
Result<std::vector<bench::IdeResult>> measureIdeFrames(platform::EglContext& context, const IdeFramesOptions& options);

// measureIdeFrames for bench::runBenchFrames, with bench frames' --quick
// and --seconds.
bench::IdeMeasure benchFramesIde();

}  // namespace ps::ide_bench
