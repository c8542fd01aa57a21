#pragma once
// The IDE's settings files (the panel layout, the UI scale, the recent
// files): one folder per user, $XDG_CONFIG_HOME/ProgrammableShading, or
// ~/.config/ProgrammableShading when XDG_CONFIG_HOME is unset or empty (the
// XDG Base Directory rule), so they follow the user rather than the working
// directory.
#include <filesystem>

#include "base/result.h"

namespace ps::ui {

// The folder for these values of XDG_CONFIG_HOME and HOME (either may be
// null); an error when neither names an absolute folder.
Result<std::filesystem::path> configFolder(const char* xdgConfigHome, const char* home);

// That folder (from the environment) / name, with the folder created if missing.
Result<std::filesystem::path> configFile(const std::filesystem::path& name);

}  // namespace ps::ui
