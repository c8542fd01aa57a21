#pragma once
// The menu bar across the top of the window: File (new shaders from the
// templates, Open, Open Recent, using the editor's file as a stage), Mesh
// (the built-in meshes, an OBJ file) and View (layout, UI scale). It only reports what was chosen; IdeApp hands
// the choice on (ui/file_commands.h does the File menu's work).
#include <filesystem>
#include <string>
#include <vector>

#include "base/scene_state.h"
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
    SetMesh,          // mesh: a built-in one, or Obj for the OBJ file already loaded
    OpenObj,          // the Open dialog for an OBJ file to draw
    SaveScene,        // write the scene file back (a scene file's window only)
    OpenScene,        // file: a scene file to show in this window instead (File > Examples)
    SetViewportQuality,  // fastViewport: View > Viewport quality
  };
  Kind kind = Kind::None;
  std::filesystem::path file;
  UiScaleChoice scale;
  MeshKind mesh = MeshKind::Plane;
  bool fastViewport = false;
};

// What the menus show besides their fixed items.
struct MainMenuView {
  std::vector<std::filesystem::path> recent;
  bool editorHasFile = false;  // an editor tab is open, so Use as ... applies
  UiScaleChoice scale;
  float monitorScale = 1.0f;   // the content scale "Match monitor" would use
  MeshKind mesh = MeshKind::Plane;  // the one drawn now
  std::filesystem::path objFile;    // the OBJ file loaded; empty: none
  std::filesystem::path sceneFile;  // the scene file shown; empty: none (no Save scene)
  std::vector<std::filesystem::path> examples;  // the shipped scene files (File > Examples)
  bool fastViewport = false;  // the Viewport draws fast (ui/viewport_quality.h)
  int fullSamples = 4;
  std::string layoutFile;  // where the panel layout is kept; empty: nowhere
};

// Draws the bar; call before the panels, which fill the space below it.
MenuAction drawMainMenu(const MainMenuView& view);

}  // namespace ps::ui
