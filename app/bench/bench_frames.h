#pragma once
// `ProgrammableShading bench frames` (and `ProgrammableShadingBench frames`):
// our scene frame against the plainest raw-GL renderer of the same draw
// (frames_floor.h), in the same run, headless on EGL (issue 15).
//
// Ours is the IDE's scene frame: a SceneSession loaded as the window loads
// it, render::drawFrame into a RenderTarget of the IDE's format (RGBA16F,
// its multisampling and resolve, or none), the uniform table applying the
// user's values. The floor draws the same vertex data with the same shader
// text, uniform values, texels and target. Per scene (frames_scenes.h) the
// two draw in turns (frames_measure.h), timed by frame_timer.h's clock, and
// the medians, their ratio and the largest pixel difference between the two
// pictures are reported as a table and as JSON (frames_report.h).
//
// Both sample the benchmarks' plain texture (plain_texture.h), not the
// shipped images, so the run is the same in both binaries.
//
// The IDE's figure (frames_report.h's "ide") comes from the function the
// binary passes in (ide_bench/ide_frames.h): the IDE's layer is not this
// one's, which links no ImGui. Both binaries pass it; without it, or with
// --scene naming a scene, the IDE is not measured and "ide" is null;
// --scene ide measures the IDE alone.
//
// Exit status: 0 when every scene was measured and the floor drew what ours
// drew; 1 when no GL context can be made or a picture differs (the floor
// would not be the same draw); 2 when a file is missing or a shader does not
// build.
#include <functional>
#include <vector>

#include "base/result.h"
#include "bench/frames_report.h"
#include "cli/options.h"
#include "platform/egl_context.h"

namespace ps::bench {

// Draws the whole IDE offscreen on the run's context, and the scene alone.
using IdeMeasure = std::function<Result<std::vector<IdeResult>>(platform::EglContext&, const cli::BenchFramesOptions&)>;

int runBenchFrames(const cli::BenchFramesOptions& options, const IdeMeasure& measureIde = {});

}  // namespace ps::bench
