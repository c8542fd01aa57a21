#pragma once
// What one `render` draws, whether the command line described it or an
// image's metadata did (--from-image). runRender turns either into pixels
// the same way, which is what makes a render from metadata match.
#include <string>
#include <vector>

#include "base/result.h"
#include "cli/options.h"
#include "live/scene_session.h"
#include "render/camera.h"

namespace ps::commands {

struct RenderJob {
  live::SceneFiles files;
  int planeQuads = 256;
  // The uniform values: a preset's JSON text from metadata (with where it
  // came from, for messages), or the command line's --preset and --set.
  std::string uniformsJson;
  std::string uniformsWhere;
  cli::UniformOverrides overrides;
  render::OrbitCamera camera;
  live::MeshKind mesh = live::MeshKind::Plane;
  float time = 0.0f;
  int width = 0;
  int height = 0;
  int samples = 4;
  int supersample = 1;
  bool transparent = false;
  // Sources that differ from what the image was made from: said, not fatal.
  std::vector<std::string> warnings;
};

Result<RenderJob> jobFromOptions(const cli::RenderOptions& options);

// Reads the record from the image's metadata; fails in words when there is
// none, when it cannot be read, or when a file it names is gone.
Result<RenderJob> jobFromImage(const std::string& image);

}  // namespace ps::commands
