#include "ui/menu_dispatch.h"

namespace ps::ui {

MainMenuView menuView(const MenuContext& c) {
  MainMenuView view;
  c.files.fillMenuView(c.ws, view);
  view.scale = c.imgui.scaleChoice();
  view.monitorScale = c.imgui.contentScale();
  view.mesh = c.ws.mesh;
  view.fastViewport = c.ws.viewport.fast;
  view.fullSamples = c.ws.viewport.fullSamples;
  if (c.panels.file()) view.layoutFile = c.panels.file()->string();
  if (c.ws.scene->hasObjMesh()) view.objFile = c.ws.scene->files().mesh;
  return view;
}

bool dispatchMenu(const MenuAction& action, MenuContext& c) {
  // What the ImGui layer and the layout met on the way (a font, a setting,
  // a damaged layout file) is said once.
  for (auto& m : c.imgui.takeMessages()) c.files.addMessage(std::move(m));
  for (auto& m : c.panels.takeMessages()) c.files.addMessage(std::move(m));
  switch (action.kind) {
    case MenuAction::Kind::None: return false;
    case MenuAction::Kind::ResetLayout: c.panels.reset(); return true;
    case MenuAction::Kind::SetUiScale: c.imgui.setScaleChoice(action.scale); return true;
    case MenuAction::Kind::SetMesh: c.ws.mesh = action.mesh; return true;
    case MenuAction::Kind::SetViewportQuality: c.ws.viewport.fast = action.fastViewport; return true;
    default: c.files.handle(action, c.ws); return true;
  }
}

}  // namespace ps::ui
