#pragma once
// The cli's file names turned into paths that exist, for the live layer.
#include "base/result.h"
#include "cli/options.h"
#include "commands/stream_copies.h"
#include "live/scene_session.h"

namespace ps::commands {

// Each name found as cli::resolveDataPath finds it, except that a name
// that is a pipe, a FIFO or a device (`<(generate.sh)`, /dev/stdin) is read
// once into `copies`, and the copy's path is the answer.
Result<live::SceneFiles> resolveSceneFiles(const cli::SceneFiles& names, StreamCopies& copies);

}  // namespace ps::commands
