#include "ui/main_menu.h"

#include <imgui.h>

namespace ps::ui {

MenuAction drawMainMenu() {
  MenuAction action = MenuAction::None;
  if (!ImGui::BeginMainMenuBar()) return action;
  if (ImGui::BeginMenu("View")) {
    if (ImGui::MenuItem("Reset layout")) action = MenuAction::ResetLayout;
    if (ImGui::MenuItem("Viewport only", "F11")) action = MenuAction::ViewportOnly;
    // Where the arrangement is kept, so a user can copy or delete it.
    const char* ini = ImGui::GetIO().IniFilename;
    ImGui::TextDisabled("Layout file: %s", ini != nullptr ? ini : "none (not kept)");
    ImGui::EndMenu();
  }
  ImGui::EndMainMenuBar();
  return action;
}

}  // namespace ps::ui
