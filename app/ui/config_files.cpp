#include "ui/config_files.h"

#include <cstdlib>
#include <system_error>

namespace ps::ui {

namespace {
bool absoluteFolder(const char* value) { return value != nullptr && value[0] == '/'; }
}  // namespace

Result<std::filesystem::path> configFolder(const char* xdgConfigHome, const char* home) {
  // The XDG spec says a relative XDG_CONFIG_HOME is invalid and to be ignored.
  std::filesystem::path config;
  if (absoluteFolder(xdgConfigHome))
    config = xdgConfigHome;
  else if (absoluteFolder(home))
    config = std::filesystem::path(home) / ".config";
  else
    return Error{"neither XDG_CONFIG_HOME nor HOME names a folder, so the IDE's settings are not kept"};
  return config / "ProgrammableShading";
}

Result<std::filesystem::path> configFile(const std::filesystem::path& name) {
  auto folder = configFolder(std::getenv("XDG_CONFIG_HOME"), std::getenv("HOME"));
  if (!folder) return folder;
  std::error_code ec;
  std::filesystem::create_directories(*folder, ec);
  if (ec)
    return Error{"cannot create " + folder->string() + " (" + ec.message() + "), so the IDE's settings are not kept"};
  return *folder / name;
}

}  // namespace ps::ui
