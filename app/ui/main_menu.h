#pragma once
// The menu bar across the top of the window: File (new shaders from the
// templates, Open, Open Recent, using the editor's file as a stage) and
// View (layout, UI scale). It only reports what was chosen; IdeApp hands
// the choice on (ui/file_commands.h does the File menu's work).
#include <filesystem>
#include <vector>

#include "ui/ui_scale.h"

namespace ps::ui {

struct MenuAction {
  enum class Kind {
    None,
    ResetLayout,
    NewVertexShader,
    NewFragmentShader,
    Open,
    OpenRecent,       // file
    ClearRecent,
    UseAsVertex,      // the editor's current file as the scene's vertex stage
    UseAsFragment,
    SetUiScale,       // scale
    ViewportOnly,     // F11: the viewport alone
  };
  Kind kind = Kind::None;
  std::filesystem::path file;
  UiScaleChoice scale;
};

// What the menus show besides their fixed items.
struct MainMenuView {
  std::vector<std::filesystem::path> recent;
  bool editorHasFile = false;  // an editor tab is open, so Use as ... applies
  UiScaleChoice scale;
  float monitorScale = 1.0f;   // the content scale "Match monitor" would use
};

// Draws the bar; call before the dockspace, which fills the space below it.
MenuAction drawMainMenu(const MainMenuView& view);

}  // namespace ps::ui
