#pragma once
#include <filesystem>

#include "cli/options.h"

namespace ps::window {

// The default command: the interactive window on the given scene.
// driverLogs: where the driver's logs are kept while Mesa's shader cache is
// on (live::setUpShaderCache); empty when it is off.
int runWindow(const cli::WindowOptions& options, const std::filesystem::path& driverLogs);

}  // namespace ps::window
