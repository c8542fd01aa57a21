#include "ui/config_files.h"

#include "ui/layout_file.h"

namespace ps::ui {

Result<std::filesystem::path> configFile(const std::filesystem::path& name) {
  auto layout = prepareLayoutFile();
  if (!layout) return Error{layout.error()};
  return layout->parent_path() / name;
}

}  // namespace ps::ui
