#pragma once
// The menu bar across the top of the window.

namespace ps::ui {

enum class MenuAction { None, ResetLayout, ViewportOnly };

// Draws the bar; call before the dockspace, which fills the space below it.
MenuAction drawMainMenu();

}  // namespace ps::ui
