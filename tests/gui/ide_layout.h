#pragma once
// Where the IDE's default layout puts its panels in a window of a given
// size: ui::panelRects (ui/panel_layout.h, the same numbers the IDE places
// its windows by) with ImGui's default style, which the IDE does not
// change: a 19-pixel menu bar (13-pixel font, frame padding 3), a 35-pixel
// status bar (one frame and 8 pixels of window padding above and below), 2
// pixels between the areas. Each rectangle is its area's, tab included. The
// GUI tests start the program with XDG_CONFIG_HOME in their own folder, so
// no saved layout of the user's moves the panels.
#include "ui/panel_layout.h"

namespace ps::test {

inline constexpr float kMenuBarH = 19.0f;
inline constexpr float kStatusBarH = 35.0f;

inline ui::PanelRects ideLayout(int width, int height, const ui::PanelLayout& layout = ui::defaultPanelLayout()) {
  return ui::panelRects(layout, {{0.0f, kMenuBarH, float(width), float(height) - kMenuBarH}, kStatusBarH, 1.0f});
}

}  // namespace ps::test
