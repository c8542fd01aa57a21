#include "ui/layout_file.h"

#include <cstdlib>
#include <system_error>

namespace ps::ui {

namespace {
bool absoluteFolder(const char* value) { return value != nullptr && value[0] == '/'; }
}  // namespace

Result<std::filesystem::path> layoutFilePath(const char* xdgConfigHome, const char* home) {
  // The XDG spec says a relative XDG_CONFIG_HOME is invalid and to be ignored.
  std::filesystem::path config;
  if (absoluteFolder(xdgConfigHome))
    config = xdgConfigHome;
  else if (absoluteFolder(home))
    config = std::filesystem::path(home) / ".config";
  else
    return Error{"neither XDG_CONFIG_HOME nor HOME names a folder, so the window layout is not kept"};
  return config / "ProgrammableShading" / "imgui.ini";
}

Result<std::filesystem::path> prepareLayoutFile() {
  auto file = layoutFilePath(std::getenv("XDG_CONFIG_HOME"), std::getenv("HOME"));
  if (!file) return file;
  std::error_code ec;
  std::filesystem::create_directories(file->parent_path(), ec);
  if (ec)
    return Error{"cannot create " + file->parent_path().string() + " (" + ec.message() +
                 "), so the window layout is not kept"};
  return file;
}

}  // namespace ps::ui
