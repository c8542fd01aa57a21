#pragma once
// `bench reload`'s compile figures: each shipped shader pair built cold (a
// text the driver's cache has never seen) and warm (the same text built
// again, as an undo or the next start builds it), through the window's path
// (ShaderSession::reload), each followed by the frame that uses it. On
// llvmpipe that first frame is where the shader becomes machine code, so
// it is reported beside compile+link; a later frame, with nothing new to
// compile, is the draw itself.
#include <filesystem>
#include <string>
#include <vector>

#include "base/result.h"
#include "bench/reload_stats.h"
#include "live/scene_session.h"
#include "render/render_target.h"

namespace ps::bench {

struct CompileFigures {
  std::string pair;  // "default.vert + phong.frag"
  int samples = 0;
  Stats coldCompileLink, coldFirstFrame, warmCompileLink, warmFirstFrame, laterFrame;
};

struct CompileRun {
  live::SceneFiles shipped;      // the shipped scene (its images, default.vert, phong.frag)
  std::filesystem::path scratch;  // where the copies are written
  live::ImageLoader loadImage;
  live::DriverLogMemory* driverLogs = nullptr;
  int samples = 5;
};

// Needs the driver's cache on (warm means nothing otherwise) and a context.
Result<std::vector<CompileFigures>> measureCompiles(const CompileRun& run, const render::RenderTarget& target);

}  // namespace ps::bench
