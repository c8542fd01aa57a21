#pragma once
// Between the menu bar and what its choices change: what the menus show,
// and handing a choice to the part of the IDE it concerns. Kept out of
// ide_app.cpp so that its frame loop stays about frames.
#include "ui/file_commands.h"
#include "ui/imgui_layer.h"
#include "ui/main_menu.h"
#include "ui/panel_window.h"
#include "ui/workspace.h"

namespace ps::ui {

struct MenuContext {
  Workspace& ws;
  FileCommands& files;
  ImGuiLayer& imgui;
  PanelWindows& panels;
};

MainMenuView menuView(const MenuContext& c);
// True when the choice moves or resizes panels, so the next frames must be drawn.
bool dispatchMenu(const MenuAction& action, MenuContext& c);

}  // namespace ps::ui
