#include "ui/font_files.h"

#include <system_error>

namespace ps::ui {

std::optional<std::filesystem::path> findFont(const std::string& name,
                                              const std::vector<std::filesystem::path>& dataDirs) {
  for (const auto& dir : dataDirs) {
    for (const auto& candidate : {dir / "fonts" / name, dir / "third_party" / "imgui" / "misc" / "fonts" / name}) {
      std::error_code ec;
      if (std::filesystem::is_regular_file(candidate, ec)) return candidate;
    }
  }
  return std::nullopt;
}

}  // namespace ps::ui
