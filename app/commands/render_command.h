#pragma once
#include <filesystem>

#include "cli/options.h"

namespace ps::commands {

// `ProgrammableShading render`: an image or a frame sequence through EGL, no
// display needed; --from-image renders again what an exported image records.
// driverLogs: as for runWindow (window/window_command.h).
int runRender(const cli::RenderOptions& options, const std::filesystem::path& driverLogs);

}  // namespace ps::commands
