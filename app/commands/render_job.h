#pragma once
// What one `render` draws, whether the command line described it or an
// image's metadata did (--from-image). runRender turns either into pixels
// the same way, through the export entry point, which is what makes a
// render from metadata match.
#include <string>
#include <vector>

#include "base/output_spec.h"
#include "base/result.h"
#include "base/scene_state.h"
#include "cli/options.h"
#include "live/scene_session.h"

namespace ps::commands {

struct RenderJob {
  live::SceneFiles files;
  SceneState scene;
  OutputSpec output;  // its format comes from --out, in the entry point
  // From an image: its record's uniform values (a preset's JSON), and where
  // they came from, for messages. Both empty when the values are the
  // command line's --preset and --set instead.
  std::string uniforms;
  std::string uniformsWhere;
  cli::UniformOverrides overrides;
  // Sources that differ from what the image was made from: said, not fatal.
  std::vector<std::string> warnings;
};

Result<RenderJob> jobFromOptions(const cli::RenderOptions& options);

// Reads the record from the --from-image image's metadata; fails in words
// when there is none, when it cannot be read, or when a file it names is
// gone. The encoding (--bits, --quality) is still the command line's.
Result<RenderJob> jobFromImage(const cli::RenderOptions& options);

}  // namespace ps::commands
