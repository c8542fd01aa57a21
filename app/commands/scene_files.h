#pragma once
// The cli's file names turned into paths that exist, for the live layer.
#include "base/result.h"
#include "cli/options.h"
#include "live/scene_session.h"

namespace ps::commands {

Result<live::SceneFiles> resolveSceneFiles(const cli::SceneFiles& names);

}  // namespace ps::commands
