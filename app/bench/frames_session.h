#pragma once
// A FrameDraw's scene session, loaded as the window loads one (the same
// SceneSession, its files found in the data folders as the command line
// finds them), sampling the benchmarks' plain texture in place of the
// shipped images (plain_texture.h). What bench frames' scenes and its IDE
// (ide_bench/ide_frames.h) both draw.
#include "base/result.h"
#include "bench/frames_scenes.h"
#include "live/scene_session.h"

namespace ps::bench {

// Fails in words when a file is missing or the shaders do not build; the
// images are uploaded before it returns.
Result<live::SceneSession> loadFrameDraw(const FrameDraw& draw);

}  // namespace ps::bench
