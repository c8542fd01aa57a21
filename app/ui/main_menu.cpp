#include "ui/main_menu.h"

#include <imgui.h>

#include <cctype>
#include <cmath>
#include <string>

#include "base/mesh_kind.h"
#include "ui/imgui_compat.h"
#include "ui/item_record.h"
#include "ui/viewport_quality.h"

namespace ps::ui {

namespace {

using Kind = MenuAction::Kind;

void drawRecent(const MainMenuView& view, MenuAction& action) {
  if (!item::BeginMenu("Open Recent", !view.recent.empty())) return;
  for (std::size_t i = 0; i < view.recent.size(); ++i) {
    const auto& file = view.recent[i];
    ImGui::PushID(int(i));
    // The name first, where the eye looks; the folder after it, dimmed.
    if (item::MenuItem(file.filename().string().c_str(), file.parent_path().string().c_str()))
      action = {Kind::OpenRecent, file, {}};
    ImGui::PopID();
  }
  ImGui::Separator();
  if (item::MenuItem("Clear the list")) action = {Kind::ClearRecent, {}, {}};
  ImGui::EndMenu();
}

void drawFileMenu(const MainMenuView& view, MenuAction& action) {
  if (!item::BeginMenu("File")) return;
  if (item::MenuItem("New vertex shader...")) action = {Kind::NewVertexShader, {}, {}};
  if (item::MenuItem("New fragment shader...")) action = {Kind::NewFragmentShader, {}, {}};
  ImGui::Separator();
  if (item::MenuItem("Open...", "Ctrl+O")) action = {Kind::Open, {}, {}};
  drawRecent(view, action);
  // One click to a shipped scene: the water with its boat, the row of materials.
  if (item::BeginMenu("Examples", !view.examples.empty())) {
    for (const auto& file : view.examples)
      if (item::MenuItem(file.stem().string().c_str(), file.filename().string().c_str()))
        action = {Kind::OpenScene, file, {}};
    ImGui::EndMenu();
  }
  if (!view.sceneFile.empty()) {
    ImGui::Separator();
    // The objects' shader files, meshes, images and uniform values, and the
    // camera; the shaders' text is saved in the editor (Ctrl+S).
    if (item::MenuItem("Save scene", view.sceneFile.filename().string().c_str())) action = {Kind::SaveScene, {}, {}};
  }
  ImGui::Separator();
  if (item::MenuItem("Use editor's file as vertex shader", nullptr, false, view.editorHasFile))
    action = {Kind::UseAsVertex, {}, {}};
  if (item::MenuItem("Use editor's file as fragment shader", nullptr, false, view.editorHasFile))
    action = {Kind::UseAsFragment, {}, {}};
  ImGui::EndMenu();
}

void drawMeshMenu(const MainMenuView& view, MenuAction& action) {
  if (!item::BeginMenu("Mesh")) return;
  for (MeshKind kind : builtInMeshes()) {
    std::string label(meshName(kind));
    label[0] = char(std::toupper(static_cast<unsigned char>(label[0])));
    if (item::MenuItem(label.c_str(), nullptr, view.mesh == kind)) action = {Kind::SetMesh, {}, {}, kind};
  }
  ImGui::Separator();
  if (!view.objFile.empty()) {
    const std::string label = view.objFile.filename().string();
    if (item::MenuItem(label.c_str(), view.objFile.parent_path().string().c_str(), view.mesh == MeshKind::Obj))
      action = {Kind::SetMesh, {}, {}, MeshKind::Obj};
  }
  if (item::MenuItem("Open OBJ...")) action = {Kind::OpenObj, {}, {}, MeshKind::Obj};
  ImGui::EndMenu();
}

void drawScaleMenu(const MainMenuView& view, MenuAction& action) {
  if (!item::BeginMenu("UI scale")) return;
  const std::string monitor = "Match monitor (" + std::to_string(int(std::lround(view.monitorScale * 100))) + "%)";
  if (item::MenuItem(monitor.c_str(), nullptr, view.scale.matchMonitor)) action = {Kind::SetUiScale, {}, {}};
  ImGui::Separator();
  for (const float step : uiScaleSteps()) {
    const std::string label = std::to_string(int(std::lround(step * 100))) + "%";
    const bool current = !view.scale.matchMonitor && std::abs(view.scale.factor - step) < 0.001f;
    if (item::MenuItem(label.c_str(), nullptr, current)) action = {Kind::SetUiScale, {}, {false, step}};
  }
  ImGui::EndMenu();
}

}  // namespace

void drawViewportQualityMenu(const MainMenuView& view, MenuAction& action) {
  if (!item::BeginMenu("Viewport quality")) return;
  for (bool fast : {false, true}) {
    std::string label = describeViewportQuality(fast, view.fullSamples);
    label[0] = char(std::toupper(static_cast<unsigned char>(label[0])));
    if (item::MenuItem(label.c_str(), nullptr, view.fastViewport == fast)) {
      action = {Kind::SetViewportQuality, {}, {}};
      action.fastViewport = fast;
    }
  }
  ImGui::TextDisabled("Exports and screenshots are always full.");
  ImGui::EndMenu();
}

MenuAction drawMainMenu(const MainMenuView& view) {
  MenuAction action;
  // Ctrl+O anywhere, as in other editors, even while typing in the editor
  // (which owns the keys while active; no text field here uses the chord),
  // as the editor reads its Ctrl+S.
  if (compat::ctrlPressed(compat::Key::O)) action = {Kind::Open, {}, {}};
  if (!ImGui::BeginMainMenuBar()) return action;
  drawFileMenu(view, action);
  drawMeshMenu(view, action);
  if (item::BeginMenu("View")) {
    if (item::MenuItem("Reset layout")) action = {Kind::ResetLayout, {}, {}};
    if (item::MenuItem("Viewport only", "F11")) action = {Kind::ViewportOnly, {}, {}};
    drawScaleMenu(view, action);
    drawViewportQualityMenu(view, action);
    // Where the arrangement is kept, so a user can copy or delete it.
    ImGui::TextDisabled("Layout file: %s", view.layoutFile.empty() ? "none (not kept)" : view.layoutFile.c_str());
    ImGui::EndMenu();
  }
  ImGui::EndMainMenuBar();
  return action;
}

}  // namespace ps::ui
