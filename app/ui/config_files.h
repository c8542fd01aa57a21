#pragma once
// The IDE's small settings files sit next to its window layout, in
// $XDG_CONFIG_HOME/ProgrammableShading (ui/layout_file.h says how that
// folder is found).
#include <filesystem>

#include "base/result.h"

namespace ps::ui {

// That folder / name, with the folder created if missing.
Result<std::filesystem::path> configFile(const std::filesystem::path& name);

}  // namespace ps::ui
