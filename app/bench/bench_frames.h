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
// Exit status: 0 when every scene was measured and the floor drew what ours
// drew; 1 when no GL context can be made or a picture differs (the floor
// would not be the same draw); 2 when a file is missing or a shader does not
// build.
#include "cli/options.h"

namespace ps::bench {

int runBenchFrames(const cli::BenchFramesOptions& options);

}  // namespace ps::bench
