#pragma once
// Where the IDE's default dock layout puts its panels in a window of a given
// size: ui::defaultLayout (the arithmetic ImGui's docking applies; the unit
// test test_dock_layout.cpp holds the two together) with ImGui's default
// style, which the IDE does not change: a 19-pixel menu bar (13-pixel font,
// frame padding 3), a 35-pixel status bar (one frame and 8 pixels of window
// padding above and below), 2 pixels between docked panels. The GUI tests
// start the program with XDG_CONFIG_HOME in their own folder, so no saved
// layout of the user's moves the panels.
#include "ui/dock_layout.h"

namespace ps::test {

inline constexpr float kMenuBarH = 19.0f;
inline constexpr float kStatusBarH = 35.0f;
inline constexpr float kDockSeparator = 2.0f;

inline ui::PanelRects ideLayout(int width, int height) {
  return ui::defaultLayout({0.0f, kMenuBarH, float(width), float(height) - kMenuBarH}, kStatusBarH, kDockSeparator);
}

}  // namespace ps::test
