#pragma once
// What one `render` draws, whether the command line described it or an
// image's metadata did (--from-image). runRender turns either into pixels
// the same way, which is what makes a render from metadata match.
#include <string>
#include <vector>

#include "base/result.h"
#include "cli/options.h"
#include "export/scene_record.h"
#include "live/scene_session.h"

namespace ps::commands {

struct RenderJob {
  live::SceneFiles files;
  // The camera, mesh, tessellation, time, size and settings, in the form
  // the image's metadata keeps them. From an image, its uniforms too.
  exporting::SceneRecord scene;
  // Where record.uniforms came from, for messages; empty when the values
  // are the command line's --preset and --set instead.
  std::string uniformsWhere;
  cli::UniformOverrides overrides;
  // Sources that differ from what the image was made from: said, not fatal.
  std::vector<std::string> warnings;
};

Result<RenderJob> jobFromOptions(const cli::RenderOptions& options);

// Reads the record from the image's metadata; fails in words when there is
// none, when it cannot be read, or when a file it names is gone.
Result<RenderJob> jobFromImage(const std::string& image);

}  // namespace ps::commands
