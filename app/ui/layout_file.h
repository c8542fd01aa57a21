#pragma once
// Where the IDE keeps its window layout (ImGui's imgui.ini): one file per
// user, $XDG_CONFIG_HOME/ProgrammableShading/imgui.ini, or under
// ~/.config when XDG_CONFIG_HOME is unset or empty (the XDG Base Directory
// rule), so the layout follows the user rather than the working directory.
#include <filesystem>

#include "base/result.h"

namespace ps::ui {

// The file for these values of XDG_CONFIG_HOME and HOME (either may be null);
// an error when neither names an absolute folder.
Result<std::filesystem::path> layoutFilePath(const char* xdgConfigHome, const char* home);

// layoutFilePath from the environment, with its folder created if missing.
Result<std::filesystem::path> prepareLayoutFile();

}  // namespace ps::ui
