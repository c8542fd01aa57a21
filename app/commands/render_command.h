#pragma once
#include "cli/options.h"

namespace ps::commands {

// `ProgrammableShading render`: an image or a frame sequence through EGL, no
// display needed; --from-image renders again what an exported image records.
int runRender(const cli::RenderOptions& options);

}  // namespace ps::commands
