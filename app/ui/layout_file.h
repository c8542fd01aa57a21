#pragma once
// The panel layout (ui/panel_layout.h) in the user's settings folder, as
// layout.json (ui/config_files.h), read at start and written whenever the
// user changes the layout. A missing file is the default layout; a damaged
// or unknown one is the default too, with a message saying why.
//
//   {"version": 1,
//    "splits": {"columns": 0.58, "left": 0.66, "rightTop": null, "right": 0.5},
//    "areas": {"top left": {"panels": ["Viewport"], "selected": 0}, ...}}
#include <filesystem>
#include <optional>
#include <string>
#include <string_view>

#include "base/result.h"
#include "ui/panel_layout.h"

namespace ps::ui {

std::string layoutJson(const PanelLayout& layout);
// Every panel in exactly one area, every share within (0, 1); otherwise why not.
Result<PanelLayout> parseLayout(std::string_view text);

struct LoadedLayout {
  PanelLayout layout;
  std::string message;  // empty, or why the default stands in for the file
};
// The user's layout.json; none when userSettings is false (a headless IDE
// keeps nothing) or there is no settings folder (the terminal says why).
std::optional<std::filesystem::path> userLayoutFile(bool userSettings);
LoadedLayout loadLayout(const std::filesystem::path& file);
Status saveLayout(const std::filesystem::path& file, const PanelLayout& layout);

}  // namespace ps::ui
